#pragma once
// SELF_COLLISION: poses the model at every frame and at sub-sampled states between frames (so
// that no joint moves more than CheckOptions::collision_step_rad between checked states), runs
// mj_kinematics + mj_collision, and reports every contact between two geoms that are not part of
// the world body whose distance is below the clearance (MuJoCo reports contacts up to the geom
// margin; the check raises the margins to the clearance on a private copy of the model and
// thresholds on mjContact::dist). A state at a frame reports frames [k, k]; a state between
// frames k and k+1 reports [k, k+1]. Frames with a non-finite value are skipped (NONFINITE).
// Fail-closed: an overflowing contact list throws (→ CHECK_ERROR).
#include "mmmsim/validate/check.hpp"

namespace mmmsim::validate {

class SelfCollisionCheck final : public Check {
 public:
  ReasonCode code() const override { return ReasonCode::SelfCollision; }
  void run(const CheckInput& input, ViolationLog& log) const override;
};

}  // namespace mmmsim::validate
