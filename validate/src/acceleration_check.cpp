#include "mmmsim/validate/acceleration_check.hpp"

#include <cmath>

namespace mmmsim::validate {

void AccelerationCheck::run(const CheckInput& in, ViolationLog& log) const {
  const Trajectory& t = *in.trajectory;
  for (int k = 1; k + 1 < t.frameCount(); ++k) {
    const double dt0_s = (t.timestamps_ms[k] - t.timestamps_ms[k - 1]) * 1e-3;
    const double dt1_s = (t.timestamps_ms[k + 1] - t.timestamps_ms[k]) * 1e-3;
    if (!(dt0_s > 0) || !(dt1_s > 0)) continue;  // TIMESTAMP / NONFINITE report it
    const double half_span_s = 0.5 * (dt0_s + dt1_s);
    for (int j = 0; j < t.jointCount(); ++j) {
      const double limit = in.limits->joint[j].acceleration;
      const double v0 = (t.q(k, j) - t.q(k - 1, j)) / dt0_s;
      const double v1 = (t.q(k + 1, j) - t.q(k, j)) / dt1_s;
      const double accel = std::abs(v1 - v0) / half_span_s;
      if (!(accel > limit)) continue;
      const JointBinding& b = t.joints[j];
      Violation v;
      v.code = ReasonCode::AccelerationLimit;
      v.frame_first = k - 1;
      v.frame_worst = k;
      v.frame_last = k + 1;
      v.joint = j;
      v.value = b.toFileUnits(accel);
      v.limit = b.toFileUnits(limit);
      v.excess = v.value - v.limit;
      log.add(v);
    }
  }
}

}  // namespace mmmsim::validate
