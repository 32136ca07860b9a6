#include "mmmsim/validate/nonfinite_check.hpp"

#include <cmath>

namespace mmmsim::validate {

void NonFiniteCheck::run(const CheckInput& in, ViolationLog& log) const {
  const Trajectory& t = *in.trajectory;
  for (int k = 0; k < t.frameCount(); ++k) {
    if (!std::isfinite(t.timestamps_ms[k])) {
      Violation v;
      v.code = ReasonCode::NonFinite;
      v.frame_first = v.frame_last = v.frame_worst = k;
      v.value = t.timestamps_ms[k];
      v.detail = "timestamp";
      log.add(v);
    }
    for (int j = 0; j < t.jointCount(); ++j) {
      if (std::isfinite(t.q(k, j))) continue;
      Violation v;
      v.code = ReasonCode::NonFinite;
      v.frame_first = v.frame_last = v.frame_worst = k;
      v.joint = j;
      v.value = t.q(k, j);
      v.detail = "position";
      log.add(v);
    }
  }
}

}  // namespace mmmsim::validate
