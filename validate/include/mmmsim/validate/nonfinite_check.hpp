#pragma once
// NONFINITE: every NaN or ±Inf, in a position (per joint, detail "position") or a timestamp
// (detail "timestamp", no joint). The other checks skip such frames; this check makes them fail.
#include "mmmsim/validate/check.hpp"

namespace mmmsim::validate {

class NonFiniteCheck final : public Check {
 public:
  ReasonCode code() const override { return ReasonCode::NonFinite; }
  void run(const CheckInput& input, ViolationLog& log) const override;
};

}  // namespace mmmsim::validate
