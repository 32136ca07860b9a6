#pragma once
// VELOCITY_LIMIT: the finite difference |q[k] − q[k−1]| / (t[k] − t[k−1]) against the joint's
// velocity limit, reported on frames [k−1, k]. Steps with Δt ≤ 0 are skipped (TIMESTAMP reports them).
#include "mmmsim/validate/check.hpp"

namespace mmmsim::validate {

class VelocityCheck final : public Check {
 public:
  ReasonCode code() const override { return ReasonCode::VelocityLimit; }
  void run(const CheckInput& input, ViolationLog& log) const override;
};

}  // namespace mmmsim::validate
