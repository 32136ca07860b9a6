#pragma once
// Motion → robot → bind → limits → check in one call: what `mmmsim check`, the scenario runner,
// adapt's re-check, batch and the Python module all do, so the gate is the same everywhere.
// The motion must already be in the robot's layout (converters/robot_motion.hpp brings an MMM
// motion there). Throws InputError for a motion the robot cannot bind, a profile naming unknown
// joints, or a start state of the wrong size; a finding is never an exception.
#include <memory>
#include <optional>

#include "mmmsim/models/robot_profile.hpp"
#include "mmmsim/validate/check_options.hpp"
#include "mmmsim/validate/robot.hpp"
#include "mmmsim/validate/run_checks.hpp"

namespace mmmsim::validate {

struct RobotCheckSettings {
  CheckOptions options;                         ///< thresholds (start_state set from `start` below)
  std::optional<models::RobotProfile> profile;  ///< instead of the robot's default profile
  bool margin_overrides_profile = false;        ///< options' margins beat the profile's per-joint ones (an explicit --margin)
  std::optional<Motion> start;                  ///< the robot's current state: first frame, robot layout
};

/// Everything one check made, kept together so reports can be written from it. input() points
/// into this object: keep it alive (and unmoved) while the CheckInput is used.
struct RobotCheck {
  std::shared_ptr<const Robot> robot;
  Trajectory trajectory;
  Limits limits;
  CheckOptions options;
  CheckResult result;

  CheckInput input() const { return {robot->model.get(), &trajectory, &limits, &options, robot->ground ? &*robot->ground : nullptr}; }
};

/// Binds `motion` (robot layout) to the robot, takes the limits (model, description, profile),
/// and runs every check.
RobotCheck checkOnRobot(std::shared_ptr<const Robot> robot, const Motion& motion, const RobotCheckSettings& settings = {});

/// The limits checkOnRobot() would use for this motion (for stages that plan against them).
Limits robotLimitsFor(const Robot& robot, const Trajectory& trajectory, const RobotCheckSettings& settings);

}  // namespace mmmsim::validate
