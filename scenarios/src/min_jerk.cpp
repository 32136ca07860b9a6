#include "mmmsim/scenarios/min_jerk.hpp"

#include <cmath>

#include "mmmsim/core/error.hpp"

namespace mmmsim::scenarios {

std::vector<Keyframe> resolveKeyframes(const LayoutPtr& layout, const std::vector<NamedKeyframe>& keyframes,
                                       const std::string& source_name) {
  if (keyframes.empty()) throw InputError(source_name + ": no keyframes");
  std::vector<Keyframe> resolved;
  Eigen::VectorXd current = Eigen::VectorXd::Zero(layout->dof());
  for (size_t i = 0; i < keyframes.size(); ++i) {
    const NamedKeyframe& kf = keyframes[i];
    if (!std::isfinite(kf.t_ms)) throw InputError(source_name + ": keyframe " + std::to_string(i) + ": time is not finite");
    if (i > 0 && !(kf.t_ms > keyframes[i - 1].t_ms))
      throw InputError(source_name + ": keyframe " + std::to_string(i) + ": time " + std::to_string(kf.t_ms) +
                       " ms is not after the previous keyframe");
    for (const auto& [name, value] : kf.values) {
      const int c = layout->componentIndex(name);
      if (c < 0) throw InputError(source_name + ": keyframe " + std::to_string(i) + ": '" + name + "' is not a joint of layout " + layout->name());
      if (!std::isfinite(value)) throw InputError(source_name + ": keyframe " + std::to_string(i) + ": '" + name + "' is not finite");
      current[c] = value;
    }
    resolved.push_back({kf.t_ms, current});
  }
  return resolved;
}

Motion synthesizeKeyframes(const LayoutPtr& layout, const std::vector<NamedKeyframe>& keyframes, double rate_hz,
                           const std::string& source_name) {
  const std::vector<Keyframe> resolved = resolveKeyframes(layout, keyframes, source_name);
  if (!(rate_hz > 0) || !std::isfinite(rate_hz)) throw InputError(source_name + ": rate must be > 0");
  return synthesizeMinJerk(layout, resolved, rate_hz, LastSample::LastKeyframe);
}

}  // namespace mmmsim::scenarios
