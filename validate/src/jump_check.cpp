#include "mmmsim/validate/jump_check.hpp"

#include <cmath>

namespace mmmsim::validate {

void JumpCheck::run(const CheckInput& in, ViolationLog& log) const {
  const Trajectory& t = *in.trajectory;
  for (int k = 1; k < t.frameCount(); ++k) {
    for (int j = 0; j < t.jointCount(); ++j) {
      const double limit = t.joints[j].translation ? in.options->jump_m : in.options->jump_rad;
      const double step = std::abs(t.q(k, j) - t.q(k - 1, j));
      if (!(step > limit)) continue;
      const JointBinding& b = t.joints[j];
      Violation v;
      v.code = ReasonCode::Jump;
      v.frame_first = v.frame_worst = k - 1;
      v.frame_last = k;
      v.joint = j;
      v.value = b.toFileUnits(step);
      v.limit = b.toFileUnits(limit);
      v.excess = v.value - v.limit;
      log.add(v);
    }
  }
}

}  // namespace mmmsim::validate
