#pragma once
// ACCELERATION_LIMIT: the second difference (v[k+½] − v[k−½]) / ((t[k+1] − t[k−1]) / 2) against the
// joint's acceleration limit, reported on frames [k−1, k+1]. Steps with Δt ≤ 0 are skipped.
#include "mmmsim/validate/check.hpp"

namespace mmmsim::validate {

class AccelerationCheck final : public Check {
 public:
  ReasonCode code() const override { return ReasonCode::AccelerationLimit; }
  void run(const CheckInput& input, ViolationLog& log) const override;
};

}  // namespace mmmsim::validate
