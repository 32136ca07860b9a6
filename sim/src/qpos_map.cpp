#include "mmmsim/sim/qpos_map.hpp"

#include <stdexcept>

#include "mmmsim/core/error.hpp"

namespace mmmsim::sim {

QposMap::QposMap(const LayoutPtr& layout, const Model& model) : layout_(layout), nq_(model.nq()) {
  if (!layout) throw std::invalid_argument("QposMap: no layout");
  const mjModel* m = model.get();
  std::string missing, wrong_type;
  for (int i = 0; i < layout->dof(); ++i) {
    const std::string& c = layout->componentName(i);
    const int id = model.jointId(c);
    const bool translation = layout->componentKind(i) == JointKind::Translation;
    if (id < 0) {
      missing += (missing.empty() ? "" : ", ") + c;
      continue;
    }
    const int type = m->jnt_type[id];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE) {
      wrong_type += (wrong_type.empty() ? "" : ", ") + c + " (not a hinge or slide)";
      continue;
    }
    if ((type == mjJNT_SLIDE) != translation)
      wrong_type += (wrong_type.empty() ? "" : ", ") + c + (translation ? " (layout: translation, model: hinge)" : " (layout: rotation, model: slide)");
    qpos_address_.push_back(m->jnt_qposadr[id]);
    scale_.push_back(translation ? 0.001 : 1.0);
  }
  if (!missing.empty())
    throw InputError("layout " + layout->name() + " does not fit model " + model.name() + ": the model has no joint " + missing);
  if (!wrong_type.empty())
    throw InputError("layout " + layout->name() + " does not fit model " + model.name() + ": " + wrong_type);
}

void QposMap::toQpos(const double* v, double* qpos) const {
  for (size_t i = 0; i < qpos_address_.size(); ++i) qpos[qpos_address_[i]] = v[i] * scale_[i];
}

void QposMap::fromQpos(const double* qpos, double* v) const {
  for (size_t i = 0; i < qpos_address_.size(); ++i) v[i] = qpos[qpos_address_[i]] / scale_[i];
}

void QposMap::toQpos(const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> qpos) const {
  if (v.size() != size() || qpos.size() != nq_)
    throw std::invalid_argument("QposMap::toQpos: sizes " + std::to_string(v.size()) + "/" + std::to_string(qpos.size()) +
                                ", expected " + std::to_string(size()) + "/" + std::to_string(nq_));
  toQpos(v.data(), qpos.data());
}

void QposMap::fromQpos(const Eigen::Ref<const Eigen::VectorXd>& qpos, Eigen::Ref<Eigen::VectorXd> v) const {
  if (v.size() != size() || qpos.size() != nq_)
    throw std::invalid_argument("QposMap::fromQpos: sizes " + std::to_string(v.size()) + "/" + std::to_string(qpos.size()) +
                                ", expected " + std::to_string(size()) + "/" + std::to_string(nq_));
  fromQpos(qpos.data(), v.data());
}

}  // namespace mmmsim::sim
