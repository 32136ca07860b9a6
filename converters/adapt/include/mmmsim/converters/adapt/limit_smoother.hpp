#pragma once
// Stage 3 of `mmmsim adapt`, mode `keep`: keep the timestamps and make the velocity and
// acceleration limits hold (as the pre-flight checker measures them) by moving the positions as
// little as possible: per joint, the least-squares closest trajectory whose finite-difference
// velocities and accelerations meet the limits and whose positions stay within given bounds.
// A convex QP per joint, solved on windows around the violations by a primal-dual interior-point
// method with pentadiagonal Newton systems. MuJoCo units (rad, m).
#include <Eigen/Core>
#include <vector>

#include "mmmsim/converters/adapt/rate_limits.hpp"

namespace mmmsim::adapt {

struct SmoothOptions {
  double limit_fraction = 0.95;  ///< solve against this fraction of each limit, in (0, 1]
  int max_iterations = 100;      ///< interior-point iterations per window solve
  double tolerance = 1e-6;       ///< residuals and mean complementarity, in units of the rows' bounds
  double max_step = 0.5;         ///< JUMP: largest |Δq| between frames [rad or m]
  int max_attempts = 3;          ///< attempts per joint, the fraction ×0.9 after one that fails verification
};

struct SmoothReport {
  bool changed = false;               ///< some joint was moved (false: the input met the limits, returned unchanged)
  std::vector<double> max_deviation;  ///< per joint, max |y − q| [rad or m] (the tracking loss)
  std::vector<double> rms_deviation;  ///< per joint, RMS of y − q over the frames [rad or m]
  std::vector<int> joint_iterations;  ///< per joint, interior-point iterations over its windows (0: unchanged)
  int iterations = 0;                 ///< total interior-point iterations
  bool converged = true;              ///< every window solve reached the tolerance
};

/// Keep mode: same timestamps (strictly increasing, in ms); per joint the closest trajectory
/// (least squares) y with |Δy_k| ≤ f·min(v·dt_k, max_step), the checker's
/// |v1 − v0| / (0.5·(dt0 + dt1)) ≤ f·a and lower ≤ y ≤ upper (pass the joint range minus the
/// JOINT_LIMIT margin; ±infinity for none), f = limit_fraction. A joint that already meets the
/// limits (strictly, at the full limits, within the bounds) is returned unchanged, bit for bit.
/// The result is verified with the checker's definitions at the full limits and clamped into the
/// bounds. Only windows around the frames the input violates are solved (frames outside keep
/// their values); a window grows while a row across its border is at a bound (the optimum would
/// move frames outside too) or its solve fails. A joint failing verification is re-solved at 0.9 × the fraction, up to max_attempts,
/// then std::runtime_error. Bad arguments (sizes, non-increasing timestamps, non-finite values,
/// limits ≤ 0, lower > upper): std::invalid_argument.
PathMatrix smoothKeep(const PathMatrix& q, const std::vector<double>& timestamps_ms, const RateLimits& limits,
                      const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const SmoothOptions& options,
                      SmoothReport* report = nullptr);

}  // namespace mmmsim::adapt
