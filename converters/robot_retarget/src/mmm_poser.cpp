// MMM forward kinematics for one mmmLayout frame (see mmm_poser.hpp).
#include "mmm_poser.hpp"

#include <stdexcept>

#include "mmmsim/core/joint_layout.hpp"
#include "mmmsim/models/mmm_model.hpp"

namespace mmmsim::converters::robot_retarget_detail {
namespace {

models::ModelDescription buildKinematicMmm(double height_m) {
  models::MmmParams params;
  params.height_m = height_m;
  params.allowed_collisions = false;  // kinematics only
  return models::buildMmm(params);
}

}  // namespace

MmmPoser::MmmPoser(double height_m) : mmm_(buildKinematicMmm(height_m)) {
  const LayoutPtr layout = mmmLayout();
  for (int q = 0; q < mmm_.dof(); ++q) {
    const int c = layout->componentIndex(mmm_.joint(q).name);
    if (c < 0) throw std::logic_error("MMM joint " + mmm_.joint(q).name + " is not in mmmLayout()");
    column_.push_back(c);
    scale_.push_back(layout->componentKind(c) == JointKind::Translation ? 1e-3 : 1.0);
  }
  qpos_ = Eigen::VectorXd::Zero(mmm_.dof());
  models::forwardKinematics(mmm_, qpos_, poses_);
  // Standing: the sole 0 m above the floor (SPEC §2: the root at 0.530 H).
  const Eigen::Vector3d p_sole = p_world_m(point("LA", "score_LSole"));
  standing_root_height_m_ = -p_sole.z();
}

int MmmPoser::body(const std::string& name) const {
  const int b = mmm_.bodyIndex(name);
  if (b < 0) throw std::invalid_argument("the MMM has no body '" + name + "'");
  return b;
}

MmmPoint MmmPoser::point(const std::string& body_name, const std::string& site) const {
  MmmPoint p{body(body_name), Eigen::Vector3d::Zero()};
  if (site.empty()) return p;
  for (const models::SiteDesc& s : mmm_.body(p.body).sites)
    if (s.name == site) return {p.body, s.pos};
  throw std::invalid_argument("the MMM body " + body_name + " has no site '" + site + "'");
}

void MmmPoser::pose(const Eigen::Ref<const Eigen::RowVectorXd>& mmm_row) {
  for (int q = 0; q < mmm_.dof(); ++q) qpos_[q] = mmm_row[column_[static_cast<size_t>(q)]] * scale_[static_cast<size_t>(q)];
  models::forwardKinematics(mmm_, qpos_, poses_);
}

void MmmPoser::poseZero() {
  qpos_.setZero();
  const int z = mmm_.jointIndex("RTtz_joint");
  if (z >= 0) qpos_[z] = standing_root_height_m_;
  models::forwardKinematics(mmm_, qpos_, poses_);
}

}  // namespace mmmsim::converters::robot_retarget_detail
