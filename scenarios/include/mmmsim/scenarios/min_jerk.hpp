#pragma once
// Minimum-jerk synthesis of a motion from keyframes (Flash & Hogan 1985): between consecutive
// keyframes every value follows q(s) = q0 + (q1 − q0)·(10 s³ − 15 s⁴ + 6 s⁵), s = (t − t0)/(t1 − t0),
// so velocity and acceleration are zero at every keyframe (rest to rest).
// Peak velocity 1.875·Δq/T, peak |acceleration| 5.774·Δq/T² for a segment of duration T.
#include <map>
#include <string>
#include <vector>

#include "mmmsim/core/motion.hpp"

namespace mmmsim::scenarios {

/// The minimum-jerk position profile: 0 at s ≤ 0, 1 at s ≥ 1.
double minJerk(double s);

/// One keyframe: a time and values for some of the layout's components (file units: rad, mm),
/// keyed by component name. Components a keyframe leaves out keep their value from the
/// previous keyframe (0 before the first).
struct Keyframe {
  double t_ms = 0;
  std::map<std::string, double> values;
};

/// Samples the keyframes at `rate_hz` from the first keyframe's time to the last (the last
/// keyframe's time is always a sample). Throws InputError when keyframes are not strictly
/// increasing in time, fewer than one, a name is not a component of the layout, or rate ≤ 0.
Motion synthesizeMinJerk(const LayoutPtr& layout, const std::vector<Keyframe>& keyframes, double rate_hz,
                         const std::string& source_name = "keyframes");

}  // namespace mmmsim::scenarios
