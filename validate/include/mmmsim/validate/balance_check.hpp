#pragma once
// BALANCE (`check --dynamics`, legged robots): the net contact wrench the motion needs (the base
// rows of the inverse dynamics, dynamics_track.hpp) must be one the stance feet can push on the
// floor. Per frame, `detail` says what failed:
//   "cop"        the centre of pressure (where the wrench's horizontal moment vanishes on the
//                floor) is less than cop_margin_mm inside the support polygon (the hull of the
//                stance feet's contact points); value = its distance outside the polygon (mm,
//                negative = inside but within the margin), limit = −cop_margin_mm;
//   "pull"       the needed normal force is ≤ 0 (the floor would have to pull); value = it (N), limit 0;
//   "friction"   |F_tangential| > μ·F_normal (μ the smallest of the contact points'); value = the
//                ratio, limit = μ;
//   "no_support" no foot is near the floor but the motion needs a wrench; value = its size (N), limit below.
// A wrench smaller than flight_force_fraction of the robot's weight (its force, and its moment
// about the centre of mass over 0.1 m, a foot's length) needs no support: ballistic flight, or a
// foot touching down unloaded, passes. Thresholds: CheckOptions::dynamics_thresholds, else the
// robot definition's `dynamics` block (models/README.md). Needs CheckInput::ground and a floating base.
#include "mmmsim/validate/check.hpp"

namespace mmmsim::validate {

class BalanceCheck final : public Check {
 public:
  ReasonCode code() const override { return ReasonCode::Balance; }
  void run(const CheckInput& input, ViolationLog& log) const override;
};

/// The lever that turns a moment into a force for the "needs no support" test [m].
inline constexpr double kFlightMomentLever_m = 0.1;

}  // namespace mmmsim::validate
