#include "mmmsim/validate/reason_code.hpp"

namespace mmmsim::validate {
namespace {
constexpr std::array<std::string_view, kReasonCodeCount> kNames{
    "JOINT_LIMIT", "VELOCITY_LIMIT", "ACCELERATION_LIMIT", "JUMP",         "SELF_COLLISION",
    "NONFINITE",   "TIMESTAMP",      "START_STATE",        "TORQUE_LIMIT", "GROUND_PENETRATION",
    "FLOATING",    "FOOT_SKATING",   "BALANCE",            "CHECK_ERROR"};
}

std::string_view codeName(ReasonCode code) { return kNames.at(static_cast<size_t>(code)); }

std::optional<ReasonCode> parseReasonCode(std::string_view name) {
  for (ReasonCode c : kAllReasonCodes)
    if (codeName(c) == name) return c;
  return std::nullopt;
}

}  // namespace mmmsim::validate
