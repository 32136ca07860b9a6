#pragma once
// JUMP: |q[k] − q[k−1]| above CheckOptions::jump_rad (for slides: jump_m, metres), reported on frames
// [k−1, k]. Independent of time: it catches discontinuities whatever the timestamps say.
#include "mmmsim/validate/check.hpp"

namespace mmmsim::validate {

class JumpCheck final : public Check {
 public:
  ReasonCode code() const override { return ReasonCode::Jump; }
  void run(const CheckInput& input, ViolationLog& log) const override;
};

}  // namespace mmmsim::validate
