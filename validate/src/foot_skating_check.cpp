#include "mmmsim/validate/foot_skating_check.hpp"

#include <cmath>
#include <stdexcept>

#include "mmmsim/validate/ground_track.hpp"

namespace mmmsim::validate {

void FootSkatingCheck::run(const CheckInput& in, ViolationLog& log) const {
  if (!in.ground) throw std::invalid_argument("the robot has no ground setup (feet and floor)");
  const models::GroundThresholds& th = in.ground->thresholds;
  const Trajectory& t = *in.trajectory;
  std::optional<GroundTrack> own;
  const GroundTrack& track = groundTrackOf(in, own);
  const double stance_m = th.stance_height_mm * 1e-3, stance_vz_m_s = th.stance_vertical_speed_mm_s * 1e-3;
  const double slip_speed_m_s = th.slip_speed_mm_s * 1e-3, slip_m = th.slip_mm * 1e-3;
  const int frames = t.frameCount();
  for (size_t f = 0; f < in.ground->feet.size(); ++f) {
    const auto& p = track.p_floor_site_m[f];
    // Step k−1 → k slides: the foot is in stance at both ends and moves along the floor. NaN
    // frames and steps with Δt ≤ 0 (TIMESTAMP's) are never sliding steps.
    auto sliding = [&](int k) {
      const double dt_s = (t.timestamps_ms[static_cast<size_t>(k)] - t.timestamps_ms[static_cast<size_t>(k - 1)]) * 1e-3;
      if (!(dt_s > 0)) return false;
      const int fi = static_cast<int>(f);
      if (!(track.foot_height_m(k, fi) <= stance_m && track.foot_height_m(k - 1, fi) <= stance_m)) return false;
      if (!(std::abs(p(k, 2) - p(k - 1, 2)) / dt_s <= stance_vz_m_s)) return false;
      return (p.row(k).head<2>() - p.row(k - 1).head<2>()).norm() / dt_s > slip_speed_m_s;
    };
    for (int k = 1; k < frames;) {
      if (!sliding(k)) {
        ++k;
        continue;
      }
      const int start = k - 1;  // the slide begins at the frame before its first sliding step
      double farthest_m = 0;
      int worst = start;
      for (; k < frames && sliding(k); ++k) {
        const double d = (p.row(k).head<2>() - p.row(start).head<2>()).norm();
        if (d > farthest_m) farthest_m = d, worst = k;
      }
      if (!(farthest_m > slip_m)) continue;
      Violation v;
      v.code = ReasonCode::FootSkating;
      v.frame_first = start;
      v.frame_last = k - 1;
      v.frame_worst = worst;
      v.site = in.ground->feet[f].site;
      v.value = farthest_m * 1e3;
      v.limit = th.slip_mm;
      v.excess = v.value - v.limit;
      log.add(v);
    }
  }
}

}  // namespace mmmsim::validate
