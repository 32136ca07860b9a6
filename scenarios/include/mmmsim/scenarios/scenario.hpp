#pragma once
// A scenario: a motion (keyframes interpolated with minimum jerk, or a motion file), the subject
// height, the robot, check thresholds, and the expected verdict with its reason codes. One JSON
// file per scenario (format: scenarios/README.md). This is the checker's own regression suite.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mmmsim/core/motion.hpp"
#include "mmmsim/scenarios/min_jerk.hpp"
#include "mmmsim/validate/check_options.hpp"
#include "mmmsim/validate/run_checks.hpp"

namespace mmmsim::scenarios {

struct Expectation {
  bool pass = true;
  /// Codes that must all be reported (for an expected fail).
  std::vector<validate::ReasonCode> codes;
  /// Further codes that may be reported without a mismatch; any other code is a mismatch.
  std::vector<validate::ReasonCode> also_allowed;
  /// For SELF_COLLISION: each pair of case-insensitive substrings must match the body (or geom)
  /// names of some reported collision, in either order.
  std::vector<std::pair<std::string, std::string>> collision_between;
  /// Case-insensitive substrings; each must match the joint of some reported violation.
  std::vector<std::string> joints;
};

struct Scenario {
  std::string name, description;
  std::filesystem::path source;          ///< the scenario file
  std::string robot = "armar3";
  double subject_height_mm = 1750;
  std::string layout = "mmm";            ///< joint layout of the keyframes / motion file
  double rate_hz = 100;
  std::vector<NamedKeyframe> keyframes;  ///< file units (rad, mm): degrees are converted on load
  std::filesystem::path motion_file;     ///< instead of keyframes (relative to the scenario file)
  validate::CheckOptions options;        ///< SPEC defaults unless the file's "check" block says otherwise
  Expectation expect;
};

/// Parses a scenario; `layout` resolves the keyframes' joint names. Throws InputError naming the
/// file (and the key) for malformed JSON, unknown keys, unknown joints or reason codes.
Scenario parseScenario(const std::string& json_text, const std::filesystem::path& source, const LayoutPtr& layout);
Scenario loadScenario(const std::filesystem::path& path, const LayoutPtr& layout);

/// The scenario's motion in its layout: minimum-jerk keyframes or the motion file.
Motion scenarioMotion(const Scenario& scenario, const LayoutPtr& layout);

/// Compares a check result with the expectation; empty when they agree, otherwise one line per
/// disagreement ("expected fail, got pass", "missing SELF_COLLISION", "unexpected JUMP", …).
std::vector<std::string> compareWithExpectation(const Expectation& expect, const validate::CheckResult& result,
                                                const validate::CheckInput& input);

}  // namespace mmmsim::scenarios
