#include "mmmsim/core/motion.hpp"

#include <algorithm>
#include <cmath>

namespace mmmsim {

Motion::Motion(LayoutPtr layout_, int frame_count)
    : layout(std::move(layout_)), timestamps_ms(frame_count, 0.0), frames(FrameMatrix::Zero(frame_count, layout->dof())) {}

TimingInfo timingOf(const Motion& motion) {
  TimingInfo info;
  info.duration_ms = motion.durationMs();
  const auto& t = motion.timestamps_ms;
  if (t.size() < 2) return info;
  std::vector<double> steps(t.size() - 1);
  for (size_t i = 1; i < t.size(); ++i) steps[i - 1] = t[i] - t[i - 1];
  info.min_step_ms = *std::min_element(steps.begin(), steps.end());
  info.max_step_ms = *std::max_element(steps.begin(), steps.end());
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  info.rate_hz = median > 0 ? 1000.0 / median : 0.0;
  const double tolerance = std::max(1e-6, 0.01 * median);
  info.regular = std::all_of(steps.begin(), steps.end(), [&](double s) { return std::abs(s - median) <= tolerance; });
  return info;
}

}  // namespace mmmsim
