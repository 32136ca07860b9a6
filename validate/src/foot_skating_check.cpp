#include "mmmsim/validate/foot_skating_check.hpp"

#include <cmath>
#include <stdexcept>

#include "mmmsim/validate/ground_track.hpp"

namespace mmmsim::validate {

std::vector<FootSlide> footSlides(const Trajectory& t, const GroundSetup& ground, const GroundTrack& track) {
  const models::GroundThresholds& th = ground.thresholds;
  const double stance_m = th.stance_height_mm * 1e-3, stance_vz_m_s = th.stance_vertical_speed_mm_s * 1e-3;
  const double slip_speed_m_s = th.slip_speed_mm_s * 1e-3;
  const int frames = t.frameCount();
  std::vector<FootSlide> slides;
  for (size_t f = 0; f < ground.feet.size(); ++f) {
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
      FootSlide s;
      s.foot = static_cast<int>(f);
      s.first = s.worst = k - 1;  // the slide begins at the frame before its first sliding step
      for (; k < frames && sliding(k); ++k) {
        const double d = (p.row(k).head<2>() - p.row(s.first).head<2>()).norm();
        if (d > s.farthest_m) s.farthest_m = d, s.worst = k;
      }
      s.last = k - 1;
      slides.push_back(s);
    }
  }
  return slides;
}

void FootSkatingCheck::run(const CheckInput& in, ViolationLog& log) const {
  if (!in.ground) throw std::invalid_argument("the robot has no ground setup (feet and floor)");
  std::optional<GroundTrack> own;
  const GroundTrack& track = groundTrackOf(in, own);
  const double slip_m = in.ground->thresholds.slip_mm * 1e-3;
  for (const FootSlide& s : footSlides(*in.trajectory, *in.ground, track)) {
    if (!(s.farthest_m > slip_m)) continue;
    Violation v;
    v.code = ReasonCode::FootSkating;
    v.frame_first = s.first;
    v.frame_last = s.last;
    v.frame_worst = s.worst;
    v.site = in.ground->feet[static_cast<size_t>(s.foot)].site;
    v.value = s.farthest_m * 1e3;
    v.limit = in.ground->thresholds.slip_mm;
    v.excess = v.value - v.limit;
    log.add(v);
  }
}

}  // namespace mmmsim::validate
