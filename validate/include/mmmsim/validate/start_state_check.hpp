#pragma once
// START_STATE: when CheckOptions::start_state is given, every joint of frame 0 must be within
// start_tolerance_rad of it (value = |q₀ − q_start|, limit = the tolerance, frames [0, 0]).
#include "mmmsim/validate/check.hpp"

namespace mmmsim::validate {

class StartStateCheck final : public Check {
 public:
  ReasonCode code() const override { return ReasonCode::StartState; }
  void run(const CheckInput& input, ViolationLog& log) const override;
};

}  // namespace mmmsim::validate
