#pragma once
// Rigid (Kabsch) fit: the rotation and translation that map model points onto measured points
// in the least-squares sense, p_measured ≈ R·p_model + t.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mmmsim::markerfit::detail {

struct RigidTransform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
};

/// Columns are corresponding points (at least 3, not collinear); proper rotation (det +1).
RigidTransform kabsch(const Eigen::Matrix3Xd& p_model, const Eigen::Matrix3Xd& p_measured);

}  // namespace mmmsim::markerfit::detail
