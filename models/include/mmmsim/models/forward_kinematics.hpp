#pragma once
// Pure-Eigen forward kinematics of a ModelDescription, independent of MuJoCo (used to test
// MuJoCo's agreement and by code that needs poses without a simulator).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "mmmsim/models/model_description.hpp"

namespace mmmsim::models {

/// Pose of a frame in the world: x_world = R_world_frame · x_frame + p_world_frame_m.
struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return R * x + p_m; }
};

/// World pose of every body (index = description body index) for a configuration in qpos order
/// (metres / radians; qpos.size() == description.dof()). Joints of one body are applied in the
/// order listed, as MuJoCo does: a hinge rotates about its anchor, a slide translates along its
/// axis, both expressed in the body frame as moved by the joints before it.
/// `poses` is resized to bodyCount() (no allocation when it already has that size).
void forwardKinematics(const ModelDescription& description, const Eigen::VectorXd& qpos, std::vector<Pose>& poses);
std::vector<Pose> forwardKinematics(const ModelDescription& description, const Eigen::VectorXd& qpos);

/// World position of a joint's anchor and world direction of its axis for a configuration
/// (the joint's own value is already applied, which does not move its anchor or axis).
struct JointFrame {
  Eigen::Vector3d anchor_world_m;
  Eigen::Vector3d axis_world;
};
std::vector<JointFrame> jointFrames(const ModelDescription& description, const Eigen::VectorXd& qpos);

/// World position of a site (searched by name); throws std::invalid_argument if unknown.
Eigen::Vector3d siteWorldPosition(const ModelDescription& description, const std::vector<Pose>& poses, const std::string& site);

}  // namespace mmmsim::models
