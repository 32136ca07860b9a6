#pragma once
// Runs scenarios: synthesize the MMM motion, convert it onto the scenario's robot (f2 for
// ARMAR-III), check it with the scenario's thresholds and the robot's profile, and compare the
// result with the expected verdict and reason codes.
#include <filesystem>
#include <string>
#include <vector>

#include "mmmsim/scenarios/scenario.hpp"
#include "mmmsim/validate/run_checks.hpp"

namespace mmmsim::scenarios {

struct ScenarioOutcome {
  std::string name;
  std::filesystem::path source;
  bool expected_pass = true;
  validate::CheckResult result;
  std::vector<std::string> codes;       ///< reason codes reported, in the fixed code order
  std::vector<std::string> mismatches;  ///< empty = as expected
  std::string summary;                  ///< the checker's text summary
  bool matches() const { return mismatches.empty(); }
};

/// Loads and runs one scenario file. Throws InputError for a bad file or an unknown robot.
ScenarioOutcome runScenarioFile(const std::filesystem::path& path);

/// The bundled scenario files (`dir`/*.json, sorted by name).
std::vector<std::filesystem::path> scenarioFiles(const std::filesystem::path& dir);

}  // namespace mmmsim::scenarios
