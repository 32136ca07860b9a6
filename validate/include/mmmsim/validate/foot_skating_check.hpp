#pragma once
// FOOT_SKATING: a foot in stance (lower than stance_height_mm above the floor at both ends of a
// step, vertical speed at most stance_vertical_speed_mm_s) that moves along the floor faster than
// slip_speed_mm_s; consecutive such steps are one slide, reported on its frames when the foot
// gets farther than slip_mm from where the slide began (value = that largest distance in mm).
// Runs only with CheckInput::ground (robots whose definition has feet and a floor); thresholds
// from the robot definition (models/README.md: defaults and their sources).
#include <vector>

#include "mmmsim/validate/check.hpp"
#include "mmmsim/validate/ground_track.hpp"

namespace mmmsim::validate {

/// One slide of a stance foot: frames [first, last] (first = the frame before its first sliding
/// step), the farthest its site got from where the slide began and at which frame.
struct FootSlide {
  int foot = 0;  ///< index into GroundSetup::feet
  int first = 0, last = 0, worst = 0;
  double farthest_m = 0;
};

/// Every slide of every foot, however short (the check reports those beyond slip_mm; adapt's
/// report gives the largest as the stance-foot slip).
std::vector<FootSlide> footSlides(const Trajectory& trajectory, const GroundSetup& ground, const GroundTrack& track);

class FootSkatingCheck final : public Check {
 public:
  ReasonCode code() const override { return ReasonCode::FootSkating; }
  void run(const CheckInput& input, ViolationLog& log) const override;
};

}  // namespace mmmsim::validate
