#pragma once
// check(): runs a set of checks over one trajectory and decides the verdict. Fail-closed: the
// verdict is "pass" only when every check ran to completion and none found anything, and the
// trajectory has at least one frame; an exception inside a check becomes a CHECK_ERROR finding.
#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "mmmsim/validate/check.hpp"

namespace mmmsim::validate {

struct CheckResult {
  bool pass = false;
  int frames = 0;
  long long checked_states = 0;          ///< kinematic states evaluated for collisions (frames + sub-states)
  std::vector<Violation> violations;     ///< merged, sorted by frame_first
  std::array<int, kReasonCodeCount> count_per_code{};  ///< indexed by ReasonCode
  /// The inverse-dynamics pass when the dynamics checks ran (CheckOptions::dynamics), for the
  /// reports (peak torque ratios, centre of pressure, support polygons); null otherwise.
  std::shared_ptr<const DynamicsTrack> dynamics;

  int count(ReasonCode code) const { return count_per_code[static_cast<size_t>(code)]; }
};

/// The eight checks of SPEC §6 in a fixed order: NONFINITE, TIMESTAMP, START_STATE,
/// JOINT_LIMIT, JUMP, VELOCITY_LIMIT, ACCELERATION_LIMIT, SELF_COLLISION.
std::vector<std::unique_ptr<Check>> defaultChecks();
/// The checks of legged robots, in this order: GROUND_PENETRATION, FLOATING, FOOT_SKATING (they
/// need CheckInput::ground).
std::vector<std::unique_ptr<Check>> groundChecks();

/// The dynamics checks (CheckOptions::dynamics): TORQUE_LIMIT, then BALANCE for a legged robot
/// (`legged`: the input has a ground setup).
std::vector<std::unique_ptr<Check>> dynamicsChecks(bool legged);

/// Runs `checks` in order over the input and composes the result.
CheckResult check(const CheckInput& input, std::span<const std::unique_ptr<Check>> checks);
/// Runs defaultChecks(), then groundChecks() when the input has a ground setup, then
/// dynamicsChecks() when CheckOptions::dynamics is on.
CheckResult check(const CheckInput& input);

/// The `count` worst violations (largest excess relative to the limit first, CHECK_ERROR and
/// NONFINITE before everything), for the summary's "worst offenders".
std::vector<const Violation*> worstViolations(const CheckResult& result, size_t count);

/// Display names: the joint's MJCF name, "geomA"/"geomB" (geom name, or "<body>#<geom id>" when
/// the geom has none).
std::string geomName(const mjModel& model, int geom_id);
/// A site's name, or "site#<id>" when it has none.
std::string siteName(const mjModel& model, int site_id);

}  // namespace mmmsim::validate
