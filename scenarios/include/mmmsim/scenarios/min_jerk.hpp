#pragma once
// Scenario keyframes by component name, resolved to full layout vectors and synthesized with
// core's minimum-jerk synthesis (mmmsim/core/min_jerk.hpp), the last keyframe always a sample.
#include <map>
#include <string>
#include <vector>

#include "mmmsim/core/min_jerk.hpp"
#include "mmmsim/core/motion.hpp"

namespace mmmsim::scenarios {

/// A keyframe as a scenario file gives it: a time and values for some of the layout's components
/// (file units: rad, mm), keyed by component name. Components a keyframe leaves out keep their
/// value from the previous keyframe (0 before the first).
struct NamedKeyframe {
  double t_ms = 0;
  std::map<std::string, double> values;
};

/// Full layout vectors for the named keyframes (held values filled in). Throws InputError naming
/// `source_name` when there are none, times are not finite or not strictly increasing, a name is
/// not a component of the layout or a value is not finite.
std::vector<Keyframe> resolveKeyframes(const LayoutPtr& layout, const std::vector<NamedKeyframe>& keyframes,
                                       const std::string& source_name = "keyframes");

/// resolveKeyframes, then synthesizeMinJerk at `rate_hz` from the first keyframe's time to the
/// last (the last keyframe's time is always a sample). Throws InputError also for rate ≤ 0.
Motion synthesizeKeyframes(const LayoutPtr& layout, const std::vector<NamedKeyframe>& keyframes, double rate_hz,
                           const std::string& source_name = "keyframes");

}  // namespace mmmsim::scenarios
