#pragma once
// Per-joint limits the checks compare against, in MuJoCo units (rad, rad/s, rad/s², N·m for
// hinges; m, m/s, m/s², N for slides). An infinite bound means "not limited": that check skips
// the joint.
#include <mujoco/mujoco.h>

#include <limits>
#include <optional>
#include <vector>

#include "mmmsim/validate/trajectory.hpp"

namespace mmmsim::validate {

inline constexpr double kUnlimited = std::numeric_limits<double>::infinity();

struct JointLimit {
  double lo = -kUnlimited, hi = kUnlimited;  ///< position range
  double velocity = kUnlimited;              ///< max |dq/dt|
  double acceleration = kUnlimited;          ///< max |d²q/dt²|
  double torque = kUnlimited;                ///< max |inverse-dynamics force| (--dynamics only)
  /// JOINT_LIMIT margin for this joint (e.g. from a robot profile); CheckOptions::limit_margin_rad (slides: limit_margin_m) when empty.
  std::optional<double> margin;
};

/// One entry per column of a Trajectory, in the same order.
struct Limits {
  std::vector<JointLimit> joint;
};

/// Position ranges from the model (`jnt_range` of limited joints); velocity, acceleration and
/// torque unlimited until a robot profile or the caller sets them.
Limits limitsFromModel(const mjModel& model, const Trajectory& trajectory);

}  // namespace mmmsim::validate
