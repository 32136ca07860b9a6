#pragma once
// One finding of a check: what (reason code), where (frame range, joint or geom pair), how bad
// (value against limit). Values are in report units: rad, rad/s, rad/s² for hinges; mm, mm/s,
// mm/s² for slides; mm for distances; ms for timestamps; N·m or N for torques.
#include <string>
#include <string_view>

#include "mmmsim/validate/reason_code.hpp"

namespace mmmsim::validate {

struct Violation {
  ReasonCode code = ReasonCode::CheckError;
  int frame_first = 0, frame_last = 0;  ///< inclusive range of frames involved
  int joint = -1;                       ///< trajectory column, −1 when not about one joint
  int geom_a = -1, geom_b = -1;         ///< MuJoCo geom ids (geom_a < geom_b) for SELF_COLLISION, GROUND_PENETRATION (geom and floor)
  int site = -1;                        ///< MuJoCo site id of the foot for FOOT_SKATING, −1 otherwise
  /// The worst value seen over the range and the limit it broke. Position: the signed joint
  /// value and the bound it crossed (lo + margin or hi − margin); velocity, acceleration, jump,
  /// start state, torque: the magnitude and the limit; collision: the signed distance
  /// (negative = penetration) and the clearance; timestamp: the step and the median step;
  /// ground penetration: the geom's signed height above the floor and −tolerance (mm); floating:
  /// the time without a foot near the floor and the limit (ms); foot skating: the distance slid
  /// and the limit (mm).
  double value = 0, limit = 0;
  /// How far beyond the limit (≥ 0, same units as value); picks the worst value when merging.
  double excess = 0;
  int frame_worst = 0;       ///< frame of the worst value (for between-frame states: the earlier frame)
  double worst_fraction = 0; ///< 0 at a frame; in (0, 1) for a state between frame_worst and the next
  bool between_frames = false;  ///< SELF_COLLISION found only in sub-sampled states, not at a frame
  /// A static, stable qualifier: TIMESTAMP "decreasing" | "repeated" | "irregular"; NONFINITE
  /// "position" | "timestamp"; CHECK_ERROR "error". Empty otherwise.
  const char* detail = "";
  std::string message;  ///< CHECK_ERROR only: what went wrong

  /// Same subject: the key under which consecutive findings merge.
  bool sameSubject(const Violation& o) const {
    return code == o.code && joint == o.joint && geom_a == o.geom_a && geom_b == o.geom_b && site == o.site &&
           std::string_view(detail) == std::string_view(o.detail);
  }
};

}  // namespace mmmsim::validate
