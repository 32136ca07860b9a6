#include "mmmsim/validate/floating_check.hpp"

#include <cmath>
#include <stdexcept>

#include "mmmsim/validate/ground_track.hpp"

namespace mmmsim::validate {

void FloatingCheck::run(const CheckInput& in, ViolationLog& log) const {
  if (!in.ground) throw std::invalid_argument("the robot has no ground setup (feet and floor)");
  const models::GroundThresholds& th = in.ground->thresholds;
  const Trajectory& t = *in.trajectory;
  std::optional<GroundTrack> own;
  const GroundTrack& track = groundTrackOf(in, own);
  const double height_m = th.floating_height_mm * 1e-3;
  // Airborne: every foot above the tolerance (a NaN frame is not airborne: it ends a stretch).
  auto airborne = [&](int k) { return (track.foot_height_m.row(k).array() > height_m).all(); };
  const int frames = t.frameCount();
  for (int k = 0; k < frames;) {
    if (!airborne(k)) {
      ++k;
      continue;
    }
    const int first = k;
    while (k + 1 < frames && airborne(k + 1)) ++k;
    const int last = k++;
    const double duration_ms = t.timestamps_ms[static_cast<size_t>(last)] - t.timestamps_ms[static_cast<size_t>(first)];
    if (!(duration_ms > th.floating_duration_ms)) continue;
    Violation v;
    v.code = ReasonCode::Floating;
    v.frame_first = v.frame_worst = first;
    v.frame_last = last;
    v.value = duration_ms;
    v.limit = th.floating_duration_ms;
    v.excess = duration_ms - th.floating_duration_ms;
    log.add(v);
  }
}

}  // namespace mmmsim::validate
