#include "mmmsim/validate/ground_penetration_check.hpp"

#include <algorithm>
#include <stdexcept>

#include "mmmsim/validate/ground_track.hpp"

namespace mmmsim::validate {

void GroundPenetrationCheck::run(const CheckInput& in, ViolationLog& log) const {
  if (!in.ground) throw std::invalid_argument("the robot has no ground setup (feet and floor)");
  const GroundSetup& g = *in.ground;
  std::optional<GroundTrack> own;
  const GroundTrack& track = groundTrackOf(in, own);
  const double limit_mm = -g.thresholds.penetration_mm;
  for (int k = 0; k < track.geom_height_m.rows(); ++k) {
    for (int i = 0; i < track.geom_height_m.cols(); ++i) {
      const double height_mm = track.geom_height_m(k, i) * 1e3;
      if (!(height_mm < limit_mm)) continue;  // NaN (a non-finite frame) is NONFINITE's
      const int geom = g.robot_geoms[static_cast<size_t>(i)];
      Violation v;
      v.code = ReasonCode::GroundPenetration;
      v.frame_first = v.frame_last = v.frame_worst = k;
      v.geom_a = std::min(geom, g.floor_geom);
      v.geom_b = std::max(geom, g.floor_geom);
      v.value = height_mm;
      v.limit = limit_mm;
      v.excess = limit_mm - height_mm;
      log.add(v);
    }
  }
}

}  // namespace mmmsim::validate
