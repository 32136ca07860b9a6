#include "mmmsim/validate/velocity_check.hpp"

#include <cmath>

namespace mmmsim::validate {

void VelocityCheck::run(const CheckInput& in, ViolationLog& log) const {
  const Trajectory& t = *in.trajectory;
  for (int k = 1; k < t.frameCount(); ++k) {
    const double dt_s = (t.timestamps_ms[k] - t.timestamps_ms[k - 1]) * 1e-3;
    if (!(dt_s > 0)) continue;  // TIMESTAMP / NONFINITE report it
    for (int j = 0; j < t.jointCount(); ++j) {
      const double limit = in.limits->joint[j].velocity;
      const double speed = std::abs(t.q(k, j) - t.q(k - 1, j)) / dt_s;
      if (!(speed > limit)) continue;
      const JointBinding& b = t.joints[j];
      Violation v;
      v.code = ReasonCode::VelocityLimit;
      v.frame_first = v.frame_worst = k - 1;
      v.frame_last = k;
      v.joint = j;
      v.value = b.toFileUnits(speed);
      v.limit = b.toFileUnits(limit);
      v.excess = v.value - v.limit;
      log.add(v);
    }
  }
}

}  // namespace mmmsim::validate
