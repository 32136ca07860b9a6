#pragma once
// The one inverse-dynamics pass the dynamics checks (TORQUE_LIMIT, BALANCE; `check --dynamics`)
// share, made once by check() like the ground track. Per frame: qpos from the trajectory; qvel and
// qacc from the quadratic through the frame and its two neighbours on the time grid (the central
// difference on a regular grid; at the first and last frame the same three-point stencil,
// one-sided); `mj_inverse` on a private copy with constraints off (no contacts, joint limits,
// friction loss: the forces the motion itself needs) → qfrc_inverse.
// Fixed-base robots (ARMAR-III): qfrc_inverse is what each joint must supply.
// Legged robots (CheckInput::ground, with the floating base as six joints base_x … base_roll):
// the six base rows of qfrc_inverse are the wrench the floor must supply. It is spread over the
// footprint points of the stance feet (points of the foot geoms within the ground thresholds'
// stance_height_mm of the floor; per foot the corners of their hull) inside linearised friction
// cones (four edges n ± μ·t, inscribed), by a non-negative least-squares fit with a small ridge (the
// least-norm, evenly spread distribution among those that fit); the joints then supply
// τ = qfrc_inverse − J_cᵀ f. The friction μ of a point: its geom's explicit <pair> with the floor
// (G1: 1), else the larger of the two geoms' (MuJoCo's rule for contype/conaffinity contacts).
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <vector>

#include "mmmsim/validate/check.hpp"
#include "mmmsim/validate/ground.hpp"
#include "mmmsim/validate/limits.hpp"
#include "mmmsim/validate/trajectory.hpp"

namespace mmmsim::validate {

struct DynamicsTrack {
  /// Frames for which the pass ran: every value of the frame and of its two stencil neighbours
  /// finite and both time steps > 0 (NONFINITE and TIMESTAMP report the others).
  std::vector<char> computed;
  /// frames × trajectory columns: the force each joint must supply [N·m for hinges, N for slides];
  /// for a legged robot after the contact forces' share, so the base columns hold what no contact
  /// could supply (≈ 0 when the wrench was realisable). NaN rows where not computed.
  StateMatrix tau;
  /// Per frame: max over the joints with a torque limit of |τ| / limit (0 when none has one), and
  /// that joint's column (−1 when none). NaN / −1 where not computed.
  Eigen::VectorXd peak_torque_ratio;
  Eigen::VectorXi peak_torque_joint;

  // Legged robots only (empty otherwise). Floor frame: x, y along the floor, z along its normal.
  bool legged = false;
  double mass_kg = 0, weight_N = 0;
  Eigen::Matrix<double, Eigen::Dynamic, 3> F_floor_N;        ///< net contact force the motion needs
  Eigen::Matrix<double, Eigen::Dynamic, 3> M_floor_Nm;       ///< its moment about the floor frame's origin
  Eigen::Matrix<double, Eigen::Dynamic, 3> p_floor_com_m;    ///< the centre of mass
  Eigen::Matrix<double, Eigen::Dynamic, 2> p_floor_cop_m;    ///< centre of pressure: where the moment's x, y vanish (NaN when F_z ≤ 0)
  /// The support polygon per frame: the convex hull (counter-clockwise) of the stance feet's
  /// contact points, floor x, y [m]; empty = no foot near the floor.
  std::vector<std::vector<Eigen::Vector2d>> support_polygon_m;
  Eigen::VectorXd cop_inside_m;    ///< signed distance of the CoP inside the support polygon (+ inside); NaN without CoP or polygon
  Eigen::VectorXd friction;        ///< the smallest friction coefficient of the frame's contact points (NaN without)
  Eigen::VectorXd residual_force_N;  ///< |net force the distributed contact forces miss| (≈ 0 when realisable)
  Eigen::VectorXi stance_feet;     ///< bit f set: foot f has a contact point
};

/// What the reports say about a pass: the largest torque ratios and the smallest CoP margin.
struct DynamicsPeaks {
  int frames_computed = 0;
  double peak_torque_ratio = NAN;  ///< over frames and joints with a torque limit; NaN when none has one
  int peak_torque_joint = -1, peak_torque_frame = -1;
  std::vector<double> peak_torque_ratio_per_joint;  ///< per trajectory column; NaN without a torque limit
  double min_cop_inside_m = NAN;  ///< legged robots: the smallest signed CoP distance inside the polygon (NaN: never defined)
  int min_cop_inside_frame = -1;
};
DynamicsPeaks dynamicsPeaks(const DynamicsTrack& track, const Limits& limits);

/// Runs the pass over `trajectory`. `ground` (legged robots) needs the six floating-base joints
/// (models::floatingBaseColumns()); without them (or without `ground`) the robot is treated as
/// fixed-base. Throws std::invalid_argument for a plane or height field as a foot geom.
DynamicsTrack trackDynamics(const mjModel& model, const Trajectory& trajectory, const Limits& limits, const GroundSetup* ground);

/// The input's shared track when check() filled it, else one computed into `own`.
const DynamicsTrack& dynamicsTrackOf(const CheckInput& input, std::optional<DynamicsTrack>& own);

}  // namespace mmmsim::validate
