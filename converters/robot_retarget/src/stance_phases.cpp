// Stance detection on the MMM motion (see stance_phases.hpp).
#include "stance_phases.hpp"

#include <algorithm>

namespace mmmsim::converters::robot_retarget_detail {

std::vector<char> stancePhases(const std::vector<Eigen::Vector3d>& p, double standing_height_m, const std::vector<double>& t_ms,
                               const StanceOptions& options) {
  const int n = static_cast<int>(p.size());
  std::vector<char> stance(static_cast<size_t>(n), 0);
  for (int k = 0; k < n; ++k) {
    // Central difference (one-sided at the ends); a single frame stands still.
    const int a = std::max(0, k - 1), b = std::min(n - 1, k + 1);
    const double dt_s = (t_ms[static_cast<size_t>(b)] - t_ms[static_cast<size_t>(a)]) * 1e-3;
    const double speed_mm_s = b > a && dt_s > 0 ? (p[static_cast<size_t>(b)] - p[static_cast<size_t>(a)]).norm() / dt_s * 1e3 : 0.0;
    const double height_mm = (p[static_cast<size_t>(k)].z() - standing_height_m) * 1e3;
    stance[static_cast<size_t>(k)] = height_mm <= options.height_mm && speed_mm_s <= options.speed_mm_s;
  }
  // Runs shorter than min_frames are a foot passing close to the floor, not a step.
  for (int k = 0; k < n;) {
    if (!stance[static_cast<size_t>(k)]) {
      ++k;
      continue;
    }
    int e = k;
    while (e < n && stance[static_cast<size_t>(e)]) ++e;
    if (e - k < options.min_frames) std::fill(stance.begin() + k, stance.begin() + e, 0);
    k = e;
  }
  return stance;
}

}  // namespace mmmsim::converters::robot_retarget_detail
