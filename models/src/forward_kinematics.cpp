#include "mmmsim/models/forward_kinematics.hpp"

#include <stdexcept>

namespace mmmsim::models {

namespace {

// Applies the body's joints to (R, p) as MuJoCo's mj_kinematics does and reports each joint's
// world anchor and axis through `frame` (may be null).
template <typename OnJoint>
void applyJoints(const BodyDesc& b, const Eigen::VectorXd& qpos, int& q, Eigen::Matrix3d& R, Eigen::Vector3d& p, OnJoint on_joint) {
  for (const JointDesc& j : b.joints) {
    const double value = qpos[q++];
    const Eigen::Vector3d anchor = R * j.pos + p;
    const Eigen::Vector3d axis = R * j.axis;
    on_joint(anchor, axis);
    if (j.type == JointType::Slide) {
      p += axis * value;
    } else {
      R = R * Eigen::AngleAxisd(value, j.axis).toRotationMatrix();
      p = anchor - R * j.pos;
    }
  }
}

void checkSize(const ModelDescription& d, const Eigen::VectorXd& qpos) {
  if (qpos.size() != d.dof())
    throw std::invalid_argument("forwardKinematics: model '" + d.name() + "' has " + std::to_string(d.dof()) +
                                " DoF, got " + std::to_string(qpos.size()) + " values");
}

}  // namespace

void forwardKinematics(const ModelDescription& d, const Eigen::VectorXd& qpos, std::vector<Pose>& poses) {
  checkSize(d, qpos);
  poses.resize(static_cast<size_t>(d.bodyCount()));
  int q = 0;
  for (int i = 0; i < d.bodyCount(); ++i) {
    const BodyDesc& b = d.body(i);
    Eigen::Matrix3d R = b.quat.toRotationMatrix();
    Eigen::Vector3d p = b.pos;
    if (b.parent >= 0) {
      const Pose& parent = poses[static_cast<size_t>(b.parent)];
      p = parent.apply(b.pos);
      R = parent.R * R;
    }
    applyJoints(b, qpos, q, R, p, [](const Eigen::Vector3d&, const Eigen::Vector3d&) {});
    poses[static_cast<size_t>(i)] = Pose{R, p};
  }
}

std::vector<Pose> forwardKinematics(const ModelDescription& d, const Eigen::VectorXd& qpos) {
  std::vector<Pose> poses;
  forwardKinematics(d, qpos, poses);
  return poses;
}

std::vector<JointFrame> jointFrames(const ModelDescription& d, const Eigen::VectorXd& qpos) {
  checkSize(d, qpos);
  std::vector<Pose> poses(static_cast<size_t>(d.bodyCount()));
  std::vector<JointFrame> frames;
  frames.reserve(static_cast<size_t>(d.dof()));
  int q = 0;
  for (int i = 0; i < d.bodyCount(); ++i) {
    const BodyDesc& b = d.body(i);
    Eigen::Matrix3d R = b.quat.toRotationMatrix();
    Eigen::Vector3d p = b.pos;
    if (b.parent >= 0) {
      const Pose& parent = poses[static_cast<size_t>(b.parent)];
      p = parent.apply(b.pos);
      R = parent.R * R;
    }
    applyJoints(b, qpos, q, R, p, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& x) { frames.push_back({a, x}); });
    poses[static_cast<size_t>(i)] = Pose{R, p};
  }
  return frames;
}

Eigen::Vector3d siteWorldPosition(const ModelDescription& d, const std::vector<Pose>& poses, const std::string& site) {
  for (int i = 0; i < d.bodyCount(); ++i)
    for (const SiteDesc& s : d.body(i).sites)
      if (s.name == site) return poses.at(static_cast<size_t>(i)).apply(s.pos);
  throw std::invalid_argument("model '" + d.name() + "' has no site '" + site + "'");
}

}  // namespace mmmsim::models
