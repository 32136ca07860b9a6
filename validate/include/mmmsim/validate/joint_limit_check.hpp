#pragma once
// JOINT_LIMIT: every frame, every joint with a finite range: the position must lie in
// [lo + margin, hi − margin] (margin = CheckOptions::limit_margin_rad, for slides limit_margin_m). One finding per joint and
// run of consecutive frames; value = the worst position, limit = the bound it crossed.
#include "mmmsim/validate/check.hpp"

namespace mmmsim::validate {

class JointLimitCheck final : public Check {
 public:
  ReasonCode code() const override { return ReasonCode::JointLimit; }
  void run(const CheckInput& input, ViolationLog& log) const override;
};

}  // namespace mmmsim::validate
