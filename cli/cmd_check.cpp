// mmmsim check MOTION [--robot armar3 | --robot g1 --robot-mjcf scene.xml | --model FILE.xml] [--from LAYOUT] [--profile FILE]
//               [--start FILE] [--dynamics] [--report out.json] [--html out.html] [thresholds …]
// The pre-flight check (SPEC §6): replays the trajectory on the robot in MuJoCo (an MMM motion —
// seed text with --from mmm, KIT XML, BVH or a scenario .json — is converted with f2 first) and
// runs every check. Exit 0 pass, 1 fail, 2 usage/input error; on an input error nothing is
// written, and each report is written atomically.
#include <filesystem>
#include <iostream>

#include "check_command.hpp"
#include "command.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim::cli {
namespace {

int runCheck(const CLI::App& sub, const CheckCommandArgs& a) {
  // Everything that can fail on input happens before anything is written.
  std::vector<std::filesystem::path> inputs = checkInputs(a.check);
  inputs.push_back(a.motion);
  for (const std::string& in : {a.model, a.robot_mjcf})
    if (!in.empty()) inputs.push_back(in);
  if (std::filesystem::path(a.robot).extension() == ".json") inputs.push_back(a.robot);
  for (const std::string& out : {a.report, a.html})
    if (!out.empty()) ensureNotAnInput(out, inputs);
  if (!a.report.empty() && a.report == a.html) throw UsageError("--report and --html name the same file");
  const CheckOutcome o = checkMotionFile(sub, a, checkCommandRobot(sub, a), !a.report.empty(), !a.html.empty());
  std::cout << o.summary;
  writeFilesAtomically({{a.report, o.json}, {a.html, o.html}});  // both or neither
  return o.exit_code();
}

}  // namespace

void registerCheck(CLI::App& app) {
  auto a = std::make_shared<CheckCommandArgs>();
  CLI::App* sub = app.add_subcommand("check", "Pre-flight check of a trajectory on a robot in MuJoCo (exit 0 pass, 1 fail, 2 input error)");
  sub->add_option("MOTION", a->motion,
                  "the trajectory: seed text format (the robot's layout, or --from mmm), KIT MMM XML or BVH (MMM), "
                  "or a scenario .json (its MMM keyframes)")
      ->required();
  sub->add_option("--report", a->report, "write the JSON report (docs/report_schema.md) here");
  sub->add_option("--html", a->html, "write the self-contained HTML report here");
  addCheckCommandOptions(sub, *a);
  addCommand(app, sub, [sub, a] { return runCheck(*sub, *a); });
}

}  // namespace mmmsim::cli
