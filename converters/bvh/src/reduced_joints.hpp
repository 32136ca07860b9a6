#pragma once
// How a reduced MMM joint (knee: α; elbow: α, β; wrist: α, γ) takes a rotation it cannot fully
// represent, and how a 3-DoF parent turns its twist so that its hinge child can follow.
// Internal to mmmsim_bvh (BVH → MMM).
#include <Eigen/Core>

#include "mmm_geometry.hpp"

namespace mmmsim::converters::detail {

/// The minimal rotation taking unit vector `from` to unit vector `to`.
Eigen::Matrix3d minimalRotation(const Eigen::Vector3d& from, const Eigen::Vector3d& to);

/// The segment's X'Z'Y' angles (α, β, γ; fixed ones 0) for the local rotation R, nearest to
/// `hint` (angles unwrapped towards it). 3-DoF joints: exact. Knee: the turn about x bringing the
/// segment direction closest to R's. Elbow (segment along z): that flexion, then the twist about
/// z. Wrist (segment along z): α and γ from the direction alone.
Eigen::Vector3d projectRotation(const Eigen::Matrix3d& R, const MmmSegment& segment, const Eigen::Vector3d& hint);

/// Turns the orientation M of a 3-DoF segment about its own direction u = M·m so that the
/// child's target direction f lies in the plane in which the child hinge (about M's x axis)
/// bends. Of the two such twists the smaller is taken; it fades in between 3° and 10° of bend,
/// where the plane becomes defined, so a straight limb keeps the twist it came with.
Eigen::Matrix3d twistToHingePlane(const Eigen::Matrix3d& M, const Eigen::Vector3d& m, const Eigen::Vector3d& f);

}  // namespace mmmsim::converters::detail
