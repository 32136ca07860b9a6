#pragma once
// Minimum-jerk synthesis of a motion from keyframes (Flash & Hogan 1985), the one implementation
// the scenarios, the stereo renderer and the checker's trajectory generator share. Between
// consecutive keyframes every component follows q(s) = q0 + (q1 − q0)·(10 s³ − 15 s⁴ + 6 s⁵),
// s = (t − t0)/(t1 − t0), so velocity and acceleration are zero at every keyframe (rest to rest).
// Peak velocity 1.875·Δq/T, peak |acceleration| 5.774·Δq/T² for a segment of duration T.
#include <Eigen/Core>
#include <vector>

#include "mmmsim/core/motion.hpp"

namespace mmmsim {

/// The minimum-jerk position profile 10 s³ − 15 s⁴ + 6 s⁵: 0 at s ≤ 0, 1 at s ≥ 1.
double minJerk(double s);

/// One keyframe: a time (ms) and one full layout vector (file units: mm, rad).
struct Keyframe {
  double t_ms = 0;
  Eigen::VectorXd q;
};

/// Where a sampling grid ends.
enum class LastSample {
  LastKeyframe,  ///< grid points before the last keyframe, then the last keyframe's time itself
  OnGrid,        ///< the last grid point at or before the last keyframe (within 1e-9 steps)
};

/// Sample times t0 + k·1000/rate_hz (ms) from the first keyframe time t0 to the last t1.
/// Throws std::invalid_argument when rate_hz is not a positive finite number or t1 < t0.
std::vector<double> sampleTimes(double t0_ms, double t1_ms, double rate_hz, LastSample last);

/// The piecewise minimum-jerk motion through `keyframes` (strictly increasing t_ms, each q of the
/// layout's size) sampled at `times_ms` (non-decreasing). A sample at a keyframe's time is that
/// keyframe's pose, exactly for all but the last (q0 + 1·(q1 − q0) there, equal to rounding);
/// samples outside the keyframes' span hold the end poses.
/// Throws std::invalid_argument on an empty list, a size mismatch or non-increasing times.
Motion synthesizeMinJerk(const LayoutPtr& layout, const std::vector<Keyframe>& keyframes,
                         const std::vector<double>& times_ms);

/// The same, sampled at sampleTimes(first, last, rate_hz, last_sample).
Motion synthesizeMinJerk(const LayoutPtr& layout, const std::vector<Keyframe>& keyframes, double rate_hz,
                         LastSample last_sample);

}  // namespace mmmsim
