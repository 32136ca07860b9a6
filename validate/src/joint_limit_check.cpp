#include "mmmsim/validate/joint_limit_check.hpp"

#include <cmath>

namespace mmmsim::validate {

void JointLimitCheck::run(const CheckInput& in, ViolationLog& log) const {
  const Trajectory& t = *in.trajectory;
  for (int k = 0; k < t.frameCount(); ++k) {
    for (int j = 0; j < t.jointCount(); ++j) {
      const JointLimit& lim = in.limits->joint[j];
      const double q = t.q(k, j);
      const double margin = lim.margin.value_or(t.joints[j].translation ? in.options->limit_margin_m : in.options->limit_margin_rad);
      const double lo = lim.lo + margin, hi = lim.hi - margin;
      double bound;
      if (q < lo) bound = lo;
      else if (q > hi) bound = hi;
      else continue;  // in range, or NaN (NONFINITE reports it)
      const JointBinding& b = t.joints[j];
      Violation v;
      v.code = ReasonCode::JointLimit;
      v.frame_first = v.frame_last = v.frame_worst = k;
      v.joint = j;
      v.value = b.toFileUnits(q);
      v.limit = b.toFileUnits(bound);
      v.excess = b.toFileUnits(std::abs(q - bound));
      log.add(v);
    }
  }
}

}  // namespace mmmsim::validate
