#pragma once
// Where a foot can push on the floor, and the support polygon those points span: candidate
// contact points of a collision geom (its bottom: the end spheres of a capsule, the corners of a
// box, …), the convex hull of points in the floor plane, and a point's signed distance to it.
// Used by the dynamics pass (dynamics_track.hpp) and BALANCE.
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <vector>

#include "mmmsim/core/convex_polygon.hpp"

namespace mmmsim::validate {

/// Appends the points of `geom` (world frame, m, for the poses in `data`) that can be its lowest
/// along the floor normal of `floor_geom`, whatever its tilt: sphere and ellipsoid their lowest
/// point; capsule the lowest points of its two end spheres; box its 8 corners; cylinder 8 rim
/// points of each cap and each cap's lowest rim point; mesh its vertices. The caller keeps those
/// near the floor. Throws std::invalid_argument for a plane or height field.
void footprintCandidates_world_m(const mjModel& model, const mjData& data, int geom, int floor_geom, std::vector<Eigen::Vector3d>& out);

// The hull and the signed distance are core's (convex_polygon.hpp), shared with the balance
// correction of converters/robot_retarget.
}  // namespace mmmsim::validate
