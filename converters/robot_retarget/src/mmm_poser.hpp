#pragma once
// World poses of the MMM's bodies and landmark points for one frame of an mmmLayout motion
// (models::forwardKinematics of buildMmm(height): pure Eigen, metres, MMM world).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "mmmsim/models/forward_kinematics.hpp"
#include "mmmsim/models/model_description.hpp"

namespace mmmsim::converters::robot_retarget_detail {

/// A point fixed in an MMM body: a site, or the body origin.
struct MmmPoint {
  int body = -1;
  Eigen::Vector3d p_body_m = Eigen::Vector3d::Zero();
};

class MmmPoser {
 public:
  explicit MmmPoser(double height_m);
  const models::ModelDescription& description() const { return mmm_; }
  /// Body index; throws std::invalid_argument for an unknown body.
  int body(const std::string& name) const;
  /// A site's point (or the body origin when `site` is empty).
  MmmPoint point(const std::string& body, const std::string& site) const;
  /// Poses for one mmmLayout row (mm, rad).
  void pose(const Eigen::Ref<const Eigen::RowVectorXd>& mmm_row);
  /// Poses of the zero pose standing on the floor (root at the standing height).
  void poseZero();
  const Eigen::Matrix3d& R_world_body(int b) const { return poses_[static_cast<size_t>(b)].R; }
  Eigen::Vector3d p_world_m(const MmmPoint& p) const { return poses_[static_cast<size_t>(p.body)].apply(p.p_body_m); }
  /// Root (hip centre) height above the floor when standing in the zero pose [m].
  double standingRootHeight_m() const { return standing_root_height_m_; }

 private:
  models::ModelDescription mmm_;
  std::vector<int> column_;     // per qpos index: mmmLayout column
  std::vector<double> scale_;   // per qpos index: file unit → m/rad
  Eigen::VectorXd qpos_;
  std::vector<models::Pose> poses_;
  double standing_root_height_m_ = 0;
};

}  // namespace mmmsim::converters::robot_retarget_detail
