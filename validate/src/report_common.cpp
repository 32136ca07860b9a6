#include "mmmsim/validate/report.hpp"

#include <cstring>

namespace mmmsim::validate {
namespace {

/// BALANCE's unit depends on what failed (balance_check.hpp).
const char* balanceUnit(const char* detail) {
  if (std::strcmp(detail, "cop") == 0) return "mm";
  if (std::strcmp(detail, "friction") == 0) return "";
  return "N";  // pull, no_support
}

}  // namespace

std::string unitOf(const Violation& v, const Trajectory& t) {
  const bool mm = v.joint >= 0 && v.joint < t.jointCount() && t.joints[v.joint].translation;
  switch (v.code) {
    case ReasonCode::JointLimit:
    case ReasonCode::Jump:
    case ReasonCode::StartState: return mm ? "mm" : "rad";
    case ReasonCode::VelocityLimit: return mm ? "mm/s" : "rad/s";
    case ReasonCode::AccelerationLimit: return mm ? "mm/s^2" : "rad/s^2";
    case ReasonCode::SelfCollision: return "mm";
    case ReasonCode::Timestamp: return "ms";
    case ReasonCode::TorqueLimit: return mm ? "N" : "N*m";
    case ReasonCode::GroundPenetration: return "mm";
    case ReasonCode::Floating: return "ms";
    case ReasonCode::FootSkating: return "mm";
    case ReasonCode::Balance: return balanceUnit(v.detail);
    case ReasonCode::NonFinite:
      return v.joint < 0 ? "ms" : (mm ? "mm" : "rad");
    case ReasonCode::CheckError: return "";
  }
  return "";
}

std::string jointNameOf(const Violation& v, const Trajectory& t) {
  if (v.joint >= 0 && v.joint < t.jointCount()) return t.joints[v.joint].name;
  return "";
}

}  // namespace mmmsim::validate
