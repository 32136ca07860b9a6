#pragma once
// FLOATING: every foot higher than GroundThresholds::floating_height_mm above the floor for longer
// than floating_duration_ms (one violation per such stretch of frames; value = its duration in ms).
// Runs only with CheckInput::ground (robots whose definition has feet and a floor); thresholds
// from the robot definition (models/README.md: defaults and their sources).
#include "mmmsim/validate/check.hpp"

namespace mmmsim::validate {

class FloatingCheck final : public Check {
 public:
  ReasonCode code() const override { return ReasonCode::Floating; }
  void run(const CheckInput& input, ViolationLog& log) const override;
};

}  // namespace mmmsim::validate
