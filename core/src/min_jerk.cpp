#include "mmmsim/core/min_jerk.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mmmsim {

double minJerk(double s) {
  if (s <= 0) return 0;
  if (s >= 1) return 1;
  return s * s * s * (10 + s * (-15 + 6 * s));
}

std::vector<double> sampleTimes(double t0_ms, double t1_ms, double rate_hz, LastSample last) {
  if (!(rate_hz > 0) || !std::isfinite(rate_hz)) throw std::invalid_argument("sampleTimes: rate must be a positive number");
  if (!(t1_ms >= t0_ms)) throw std::invalid_argument("sampleTimes: the last time is before the first");
  const double step_ms = 1000.0 / rate_hz;
  std::vector<double> times;
  if (last == LastSample::OnGrid) {
    const long frames = static_cast<long>(std::floor((t1_ms - t0_ms) / step_ms + 1e-9)) + 1;
    times.reserve(static_cast<size_t>(frames));
    for (long k = 0; k < frames; ++k) times.push_back(t0_ms + k * step_ms);
    return times;
  }
  for (long k = 0;; ++k) {
    const double t = t0_ms + k * step_ms;
    if (t > t1_ms - 1e-9 * std::max(1.0, std::abs(t1_ms))) break;
    times.push_back(t);
  }
  times.push_back(t1_ms);
  return times;
}

Motion synthesizeMinJerk(const LayoutPtr& layout, const std::vector<Keyframe>& keyframes,
                         const std::vector<double>& times_ms) {
  if (keyframes.empty()) throw std::invalid_argument("synthesizeMinJerk: no keyframes");
  for (size_t k = 0; k < keyframes.size(); ++k) {
    if (keyframes[k].q.size() != layout->dof()) throw std::invalid_argument("synthesizeMinJerk: keyframe size does not match the layout");
    if (k && !(keyframes[k].t_ms > keyframes[k - 1].t_ms)) throw std::invalid_argument("synthesizeMinJerk: keyframe times must increase");
  }
  Motion motion(layout, static_cast<int>(times_ms.size()));
  size_t segment = 0;  // the segment [segment, segment + 1] whose start is the last keyframe at or before t
  for (size_t i = 0; i < times_ms.size(); ++i) {
    const double t = times_ms[i];
    const auto row = static_cast<Eigen::Index>(i);
    motion.timestamps_ms[i] = t;
    if (keyframes.size() == 1) {
      motion.frames.row(row) = keyframes[0].q.transpose();
      continue;
    }
    while (segment + 2 < keyframes.size() && t >= keyframes[segment + 1].t_ms) ++segment;
    const Keyframe& a = keyframes[segment];
    const Keyframe& b = keyframes[segment + 1];
    const double s = minJerk((t - a.t_ms) / (b.t_ms - a.t_ms));
    motion.frames.row(row) = (a.q + s * (b.q - a.q)).transpose();
  }
  return motion;
}

Motion synthesizeMinJerk(const LayoutPtr& layout, const std::vector<Keyframe>& keyframes, double rate_hz,
                         LastSample last_sample) {
  if (keyframes.empty()) throw std::invalid_argument("synthesizeMinJerk: no keyframes");
  return synthesizeMinJerk(layout, keyframes, sampleTimes(keyframes.front().t_ms, keyframes.back().t_ms, rate_hz, last_sample));
}

}  // namespace mmmsim
