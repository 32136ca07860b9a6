#pragma once
// TORQUE_LIMIT (`check --dynamics`): the force a joint must supply for the motion (inverse
// dynamics, dynamics_track.hpp; legged robots after the stance feet's contact forces) above its
// limit, |τ| > JointLimit::torque, at a frame. Limits: G1 the actuators' forcerange; ARMAR-III
// where its profile gives torque_limit (N·m; N for the platform's slides), none by default.
// Value = |τ| (N·m or N), limit = the joint's; consecutive frames of one joint merge.
#include "mmmsim/validate/check.hpp"

namespace mmmsim::validate {

class TorqueLimitCheck final : public Check {
 public:
  ReasonCode code() const override { return ReasonCode::TorqueLimit; }
  void run(const CheckInput& input, ViolationLog& log) const override;
};

}  // namespace mmmsim::validate
