#pragma once
// TIMESTAMP: each step t[k] − t[k−1] is checked, reported on frames [k−1, k]: < 0 "decreasing",
// = 0 "repeated", more than CheckOptions::timestamp_tolerance × the median step away from the
// median "irregular" (value = the step, limit = the median step, in ms).
#include "mmmsim/validate/check.hpp"

namespace mmmsim::validate {

class TimestampCheck final : public Check {
 public:
  ReasonCode code() const override { return ReasonCode::Timestamp; }
  void run(const CheckInput& input, ViolationLog& log) const override;
};

}  // namespace mmmsim::validate
