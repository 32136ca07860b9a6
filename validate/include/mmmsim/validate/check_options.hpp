#pragma once
// Thresholds of the checks (SPEC §6 defaults). Hinges in radians; slide joints (ARMAR-III's
// platform) have their own thresholds in metres.
#include <Eigen/Core>
#include <optional>

#include "mmmsim/models/robot_definition.hpp"

namespace mmmsim::validate {

struct CheckOptions {
  double limit_margin_rad = 0.005;     ///< JOINT_LIMIT, hinges: allowed range is [lo + margin, hi − margin]
  double limit_margin_m = 0.005;       ///< JOINT_LIMIT, slides: the same in metres
  double jump_rad = 0.5;               ///< JUMP, hinges: largest allowed |Δq| between consecutive frames
  double jump_m = 0.5;                 ///< JUMP, slides: the same in metres
  double clearance_mm = 0.0;           ///< SELF_COLLISION: smallest allowed distance between checked geoms
  double collision_step_rad = 0.02;    ///< SELF_COLLISION: largest joint motion between checked states
  double start_tolerance_rad = 0.01;   ///< START_STATE: largest allowed |q₀ − q_current| per joint
  double timestamp_tolerance = 0.01;   ///< TIMESTAMP: a step may differ from the median step by this fraction
  bool check_between_frames = true;    ///< SELF_COLLISION also in sub-sampled states between frames
  /// The dynamics checks (`check --dynamics`): TORQUE_LIMIT from inverse dynamics and, for legged
  /// robots, BALANCE (dynamics_track.hpp). Off by default: without it nothing of them runs.
  bool dynamics = false;
  /// BALANCE thresholds instead of the robot definition's `dynamics` block (GroundSetup::dynamics;
  /// defaults in models::DynamicsThresholds).
  std::optional<models::DynamicsThresholds> dynamics_thresholds;
  /// The robot's current state (one value per trajectory column, MuJoCo units); START_STATE is
  /// checked only when it is given.
  std::optional<Eigen::VectorXd> start_state;
};

}  // namespace mmmsim::validate
