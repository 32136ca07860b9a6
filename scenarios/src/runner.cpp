#include "mmmsim/scenarios/runner.hpp"

#include <algorithm>

#include "mmmsim/core/error.hpp"
#include "mmmsim/validate/report.hpp"
#include "mmmsim/converters/robot_motion.hpp"
#include "mmmsim/validate/check_on_robot.hpp"

namespace mmmsim::scenarios {

ScenarioOutcome runScenarioFile(const std::filesystem::path& path) {
  const Scenario s = loadScenario(path, mmmLayout());
  std::shared_ptr<const validate::Robot> robot;
  try {
    robot = validate::robotByName(s.robot);
  } catch (const UsageError& e) {
    throw InputError(path.string() + ": " + e.what());
  }
  const Motion motion =
      converters::motionOnRobot(scenarioMotion(s, mmmLayout()), robot->layout, robot->description ? &*robot->description : nullptr, robot->name);
  validate::RobotCheckSettings settings;
  settings.options = s.options;
  const validate::RobotCheck checked = validate::checkOnRobot(robot, motion, settings);
  const validate::CheckInput input = checked.input();
  ScenarioOutcome out;
  out.name = s.name;
  out.source = path;
  out.expected_pass = s.expect.pass;
  out.result = checked.result;
  for (validate::ReasonCode c : validate::kAllReasonCodes)
    if (out.result.count(c) > 0) out.codes.emplace_back(validate::codeName(c));
  out.mismatches = compareWithExpectation(s.expect, out.result, input);
  out.summary = validate::formatSummary(out.result, input, {robot->name, path.string(), "mmm", ""});
  return out;
}

std::vector<std::filesystem::path> scenarioFiles(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
  if (ec) throw InputError(dir.string() + ": cannot list scenarios: " + ec.message());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace mmmsim::scenarios
