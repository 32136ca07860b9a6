#pragma once
// GROUND_PENETRATION: a robot collision geom whose lowest point is more than GroundThresholds::penetration_mm
// below the floor plane, per frame (geom and floor as the pair; value = its signed height in mm).
// Runs only with CheckInput::ground (robots whose definition has feet and a floor); thresholds
// from the robot definition (models/README.md: defaults and their sources).
#include "mmmsim/validate/check.hpp"

namespace mmmsim::validate {

class GroundPenetrationCheck final : public Check {
 public:
  ReasonCode code() const override { return ReasonCode::GroundPenetration; }
  void run(const CheckInput& input, ViolationLog& log) const override;
};

}  // namespace mmmsim::validate
