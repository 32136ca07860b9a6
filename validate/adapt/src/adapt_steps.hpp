#pragma once
// What both adapt pipelines share (adapt.cpp: ARMAR-III through f2; adapt_definition.cpp: a robot
// given by its definition through the generic retargeting): the timing stage in the chosen mode,
// trajectory matrix → robot motion, and a check finding the rounds could not repair in words.
#include <chrono>
#include <string>
#include <vector>

#include "mmmsim/validate/adapt/adapt.hpp"
#include "mmmsim/validate/adapt/robot_setup.hpp"

namespace mmmsim::adapt {

using Clock = std::chrono::steady_clock;
inline double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// A robot-layout motion (file units) from a trajectory matrix (MuJoCo units).
Motion toMotion(const validate::Trajectory& binding, const LayoutPtr& layout, const FrameMatrix& q, const std::vector<double>& t_ms);

struct TimedOutput {
  FrameMatrix q;
  std::vector<double> t_ms;
  std::vector<double> path_s;  ///< per output frame: where on the path it lies
};

/// Stage 3 in the chosen mode, planned against `limit_fraction` of `rates` (keep mode: also the
/// bounds). Fills out.retime / out.smooth / out.retimed; throws std::runtime_error when no plan
/// meets the limits.
TimedOutput timePath(const FrameMatrix& path, const std::vector<double>& timestamps_ms, const PlanningBounds& bounds, const RateLimits& rates,
                     const AdaptOptions& options, double limit_fraction, AdaptResult& out);

/// "JOINT_LIMIT knee: …" / "pair: clearance …": one finding of the final check the rounds could not
/// repair. `infeasible_path` (per path frame) marks frames the retargeting could not satisfy.
Unresolved describeUnresolved(const validate::Violation& v, const validate::CheckInput& in, const std::vector<char>& infeasible_path,
                              const std::vector<double>& path_s);

}  // namespace mmmsim::adapt
