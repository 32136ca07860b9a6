#include "mmmsim/sim/model.hpp"

#include <stdexcept>

#include "mmmsim/core/error.hpp"
#include "mmmsim/models/mjcf_writer.hpp"
#include "mmmsim/models/mujoco_compile.hpp"

namespace mmmsim::sim {

Model::Model(mjModel* m, std::string warning, std::string name)
    : model_(m, Deleter{}), warning_(std::move(warning)), name_(std::move(name)) {}

Model Model::fromMjcf(const std::string& mjcf_text, const std::string& source_name) {
  std::string warning;
  mjModel* m = models::compileMjcf(mjcf_text, source_name, &warning);
  return Model(m, warning, source_name);
}

Model Model::fromDescription(const models::ModelDescription& description) {
  return fromMjcf(models::writeMjcf(description), description.name() + ".xml");
}

Model Model::fromFile(const std::string& path) {
  std::string warning;
  mjModel* m = models::compileMjcfFile(path, &warning);
  return Model(m, warning, path);
}

int Model::jointId(const std::string& name) const { return mj_name2id(model_.get(), mjOBJ_JOINT, name.c_str()); }
int Model::bodyId(const std::string& name) const { return mj_name2id(model_.get(), mjOBJ_BODY, name.c_str()); }
int Model::siteId(const std::string& name) const { return mj_name2id(model_.get(), mjOBJ_SITE, name.c_str()); }
int Model::geomId(const std::string& name) const { return mj_name2id(model_.get(), mjOBJ_GEOM, name.c_str()); }
int Model::cameraId(const std::string& name) const { return mj_name2id(model_.get(), mjOBJ_CAMERA, name.c_str()); }

namespace {
int require(int id, const std::string& model, const char* what, const std::string& name) {
  if (id < 0) throw InputError("model " + model + " has no " + what + " '" + name + "'");
  return id;
}
}  // namespace

int Model::requireJoint(const std::string& name) const { return require(jointId(name), name_, "joint", name); }
int Model::requireSite(const std::string& name) const { return require(siteId(name), name_, "site", name); }
int Model::requireBody(const std::string& name) const { return require(bodyId(name), name_, "body", name); }

Data::Data(const Model& model) : model_(model), data_(mj_makeData(model.get())) {
  if (!data_) throw std::runtime_error("MuJoCo: mj_makeData failed for " + model.name());
}

void Data::setQpos(const double* qpos, bool collide) {
  const mjModel* m = model_.get();
  mju_copy(data_->qpos, qpos, m->nq);
  mju_zero(data_->qvel, m->nv);
  kinematics();
  if (collide) mj_collision(m, data_.get());
}

void Data::kinematics() {
  mj_kinematics(model_.get(), data_.get());
  mj_comPos(model_.get(), data_.get());
  mj_camlight(model_.get(), data_.get());
}

ModelCopy::ModelCopy(const Model& source, const std::function<void(mjModel&)>& tune) : ModelCopy(*source.get(), source.name(), tune) {}

ModelCopy::ModelCopy(const mjModel& source, std::string name, const std::function<void(mjModel&)>& tune, WithData with_data)
    : model_(mj_copyModel(nullptr, &source)), name_(std::move(name)) {
  if (!model_) throw std::runtime_error("MuJoCo: mj_copyModel failed for " + name_);
  if (tune) tune(*model_);
  if (with_data == WithData::No) return;
  data_.reset(mj_makeData(model_.get()));
  if (!data_) throw std::runtime_error("MuJoCo: mj_makeData failed for a copy of " + name_);
  mju_copy(data_->qpos, model_->qpos0, model_->nq);
}

void ModelCopy::setQposAt(const std::vector<int>& qpos_adr, const double* values) {
  for (size_t j = 0; j < qpos_adr.size(); ++j) data_->qpos[qpos_adr[j]] = values[j];
  mj_kinematics(model_.get(), data_.get());
}

}  // namespace mmmsim::sim
