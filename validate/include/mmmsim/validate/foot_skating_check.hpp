#pragma once
// FOOT_SKATING: a foot in stance (lower than stance_height_mm above the floor at both ends of a
// step, vertical speed at most stance_vertical_speed_mm_s) that moves along the floor faster than
// slip_speed_mm_s; consecutive such steps are one slide, reported on its frames when the foot
// gets farther than slip_mm from where the slide began (value = that largest distance in mm).
// Runs only with CheckInput::ground (robots whose definition has feet and a floor); thresholds
// from the robot definition (models/README.md: defaults and their sources).
#include "mmmsim/validate/check.hpp"

namespace mmmsim::validate {

class FootSkatingCheck final : public Check {
 public:
  ReasonCode code() const override { return ReasonCode::FootSkating; }
  void run(const CheckInput& input, ViolationLog& log) const override;
};

}  // namespace mmmsim::validate
