#include "mmmsim/scenarios/min_jerk.hpp"

#include <cmath>

#include "mmmsim/core/error.hpp"

namespace mmmsim::scenarios {

double minJerk(double s) {
  if (s <= 0) return 0;
  if (s >= 1) return 1;
  return s * s * s * (10 + s * (-15 + 6 * s));
}

Motion synthesizeMinJerk(const LayoutPtr& layout, const std::vector<Keyframe>& keyframes, double rate_hz,
                         const std::string& source_name) {
  if (keyframes.empty()) throw InputError(source_name + ": no keyframes");
  if (!(rate_hz > 0) || !std::isfinite(rate_hz)) throw InputError(source_name + ": rate must be > 0");
  const int dof = layout->dof();
  // Resolve every keyframe to a full vector (held values filled in).
  std::vector<Eigen::VectorXd> poses;
  Eigen::VectorXd current = Eigen::VectorXd::Zero(dof);
  for (size_t i = 0; i < keyframes.size(); ++i) {
    const Keyframe& kf = keyframes[i];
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
    poses.push_back(current);
  }
  const double t0 = keyframes.front().t_ms, t1 = keyframes.back().t_ms;
  const double step_ms = 1000.0 / rate_hz;
  std::vector<double> times;
  for (long k = 0;; ++k) {
    const double t = t0 + k * step_ms;
    if (t > t1 - 1e-9 * std::max(1.0, std::abs(t1))) break;
    times.push_back(t);
  }
  times.push_back(t1);
  Motion motion(layout, static_cast<int>(times.size()));
  size_t seg = 0;
  for (size_t k = 0; k < times.size(); ++k) {
    const double t = times[k];
    motion.timestamps_ms[k] = t;
    while (seg + 1 < keyframes.size() - 1 && t >= keyframes[seg + 1].t_ms) ++seg;
    if (keyframes.size() == 1) {
      motion.frames.row(k) = poses[0].transpose();
      continue;
    }
    const double a = keyframes[seg].t_ms, b = keyframes[seg + 1].t_ms;
    const double s = minJerk((t - a) / (b - a));
    motion.frames.row(k) = (poses[seg] + s * (poses[seg + 1] - poses[seg])).transpose();
  }
  return motion;
}

}  // namespace mmmsim::scenarios
