#pragma once
// The one interface every pre-flight check implements (one concrete check per file, like mink's
// limits). A check reads the trajectory, the limits and the thresholds, and reports what it finds
// to a ViolationLog; it never changes its input. `check()` (run_checks.hpp) composes them.
#include <mujoco/mujoco.h>

#include "mmmsim/validate/check_options.hpp"
#include "mmmsim/validate/ground.hpp"
#include "mmmsim/validate/limits.hpp"
#include "mmmsim/validate/reason_code.hpp"
#include "mmmsim/validate/trajectory.hpp"
#include "mmmsim/validate/violation_log.hpp"

namespace mmmsim::validate {

struct GroundTrack;    // ground_track.hpp
struct DynamicsTrack;  // dynamics_track.hpp

/// Everything a check may read. All pointers but `ground` are non-null and outlive the run;
/// `limits` and `trajectory` have one entry per joint column. `ground` is set for legged robots
/// (feet and a floor): only then do the ground checks run.
struct CheckInput {
  const mjModel* model = nullptr;
  const Trajectory* trajectory = nullptr;
  const Limits* limits = nullptr;
  const CheckOptions* options = nullptr;
  const GroundSetup* ground = nullptr;
  /// The ground checks' shared pass over the trajectory (ground_track.hpp), filled by check() so
  /// that the trajectory is posed once for all of them; null = each computes it itself.
  const GroundTrack* ground_track = nullptr;
  /// The dynamics checks' shared inverse-dynamics pass (dynamics_track.hpp), filled by check()
  /// when CheckOptions::dynamics is on; null = each computes it itself.
  const DynamicsTrack* dynamics_track = nullptr;
};

class Check {
 public:
  virtual ~Check() = default;
  /// The reason code this check reports.
  virtual ReasonCode code() const = 0;
  /// Appends its findings to `log`. May throw; `check()` turns an exception into CHECK_ERROR.
  virtual void run(const CheckInput& input, ViolationLog& log) const = 0;
};

}  // namespace mmmsim::validate
