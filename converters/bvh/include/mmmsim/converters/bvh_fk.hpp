#pragma once
// Forward kinematics of a BVH skeleton (pure Eigen), in the file's own axes and length unit.
//
// Joint j's frame in its parent's frame: translation = OFFSET, or — when the joint has position
// channels — the position channel values (they replace the OFFSET, as Blender reads them);
// rotation = the rotation channels composed in file order, R = R_c1·R_c2·R_c3 (intrinsic: the
// first listed channel turns about the parent-aligned axis). In the rest pose (all channels 0)
// every joint frame is aligned with the file's world axes.
#include <Eigen/Core>
#include <vector>

#include "mmmsim/converters/bvh.hpp"

namespace mmmsim::converters {

/// World poses of one frame: x_world = R_world_joint[j] · x_joint + p_world_joint[j].
struct BvhPose {
  std::vector<Eigen::Matrix3d> R_world_joint;
  std::vector<Eigen::Vector3d> p_world_joint;     ///< file units
  std::vector<Eigen::Vector3d> p_world_end_site;  ///< all End Sites, joint by joint in file order
};

/// Local rotation of joint j for one motion line (`row` = channel_count values, degrees).
Eigen::Matrix3d bvhLocalRotation(const BvhJoint& joint, const double* row);

/// The pose of one motion line; `row` == nullptr gives the rest pose. `pose` is resized only
/// when its sizes differ (no allocation per frame when reused).
void bvhForwardKinematics(const BvhSkeleton& skeleton, const double* row, BvhPose& pose);

/// Index of the first End Site of joint j in BvhPose::p_world_end_site, or −1 when it has none.
int bvhEndSiteIndex(const BvhSkeleton& skeleton, int joint);

/// Extent of the rest pose along a file axis (max − min over joints and End Sites), file units:
/// the skeleton's height when `up` is its up axis.
double bvhRestExtent(const BvhSkeleton& skeleton, Axis up);

/// The length unit that makes the rest-pose height a plausible adult height (1.2 … 2.3 m),
/// trying metres, centimetres, millimetres and inches; Unknown when none does.
BvhUnit bvhGuessUnit(const BvhSkeleton& skeleton, Axis up);

}  // namespace mmmsim::converters
