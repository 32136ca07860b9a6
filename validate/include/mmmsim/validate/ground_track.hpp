#pragma once
// Where the robot is relative to the floor at every frame: the one pass of mj_kinematics that the
// ground checks share. Heights are exact for MuJoCo's primitives (the lowest point of a sphere,
// capsule, cylinder, box or ellipsoid along the floor normal, from its pose and size) and for
// meshes (their lowest vertex); a plane or height field on a moving body is refused.
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "mmmsim/validate/check.hpp"
#include "mmmsim/validate/ground.hpp"
#include "mmmsim/validate/trajectory.hpp"

namespace mmmsim::validate {

/// Signed height [m] of the lowest point of `geom` above the floor plane `floor_geom` (negative =
/// below) for the poses in `data` (after mj_kinematics). Throws std::invalid_argument for a
/// plane or height field.
double lowestPointAboveFloor_m(const mjModel& model, const mjData& data, int geom, int floor_geom);

struct GroundTrack {
  /// frames × GroundSetup::robot_geoms: each geom's lowest point above the floor [m]; NaN rows for
  /// non-finite frames (NONFINITE reports them).
  Eigen::MatrixXd geom_height_m;
  /// frames × feet: the foot's height, the lowest of its geoms [m].
  Eigen::MatrixXd foot_height_m;
  /// Per foot, frames × 3: its site in the floor's frame (x, y along the floor, z up from it) [m].
  std::vector<Eigen::Matrix<double, Eigen::Dynamic, 3>> p_floor_site_m;
};

/// Poses a private copy of `model` at every frame of `trajectory` and measures `ground`.
GroundTrack trackGround(const mjModel& model, const Trajectory& trajectory, const GroundSetup& ground);

/// The input's shared track when check() filled it, else one computed into `own`.
const GroundTrack& groundTrackOf(const CheckInput& input, std::optional<GroundTrack>& own);

}  // namespace mmmsim::validate
