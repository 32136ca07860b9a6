#pragma once
// The stable reason codes of the pre-flight checker (SPEC §6). Their names appear verbatim in
// reports and on stdout; never rename one, only add (before CHECK_ERROR, which stays last; the
// numeric values are internal: array indices, never written).
#include <array>
#include <optional>
#include <string_view>

namespace mmmsim::validate {

enum class ReasonCode : int {
  JointLimit = 0,     ///< JOINT_LIMIT: position outside [lo + margin, hi − margin]
  VelocityLimit,      ///< VELOCITY_LIMIT: |Δq/Δt| above the joint's velocity limit
  AccelerationLimit,  ///< ACCELERATION_LIMIT: |second difference| above the acceleration limit
  Jump,               ///< JUMP: |Δq| between consecutive frames above the jump threshold
  SelfCollision,      ///< SELF_COLLISION: a checked geom pair closer than the clearance
  NonFinite,          ///< NONFINITE: NaN or ±Inf in a position or timestamp
  Timestamp,          ///< TIMESTAMP: decreasing, repeated or irregular timestamps
  StartState,         ///< START_STATE: first frame farther than a tolerance from the robot's state
  TorqueLimit,        ///< TORQUE_LIMIT: inverse-dynamics torque above the profile's limit (--dynamics)
  GroundPenetration,  ///< GROUND_PENETRATION: a robot geom's lowest point below the floor by more than the tolerance
  Floating,           ///< FLOATING: no foot near the floor for longer than the limit
  FootSkating,        ///< FOOT_SKATING: a stance foot slides horizontally farther than the limit
  Balance,            ///< BALANCE: the contact wrench the motion needs is not realisable by the stance feet (--dynamics)
  CheckError,         ///< CHECK_ERROR: a check could not run (fail-closed: never a pass)
};

inline constexpr int kReasonCodeCount = 14;

/// All codes in their fixed order (the order of `summary` in reports).
inline constexpr std::array<ReasonCode, kReasonCodeCount> kAllReasonCodes{
    ReasonCode::JointLimit, ReasonCode::VelocityLimit, ReasonCode::AccelerationLimit, ReasonCode::Jump,
    ReasonCode::SelfCollision, ReasonCode::NonFinite, ReasonCode::Timestamp, ReasonCode::StartState,
    ReasonCode::TorqueLimit, ReasonCode::GroundPenetration, ReasonCode::Floating, ReasonCode::FootSkating,
    ReasonCode::Balance, ReasonCode::CheckError};

/// "JOINT_LIMIT", "VELOCITY_LIMIT", ….
std::string_view codeName(ReasonCode code);
/// Inverse of codeName; nullopt for an unknown name.
std::optional<ReasonCode> parseReasonCode(std::string_view name);

}  // namespace mmmsim::validate
