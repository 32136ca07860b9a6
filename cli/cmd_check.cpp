// mmmsim check MOTION [--robot armar3 | --model FILE.xml] [--from LAYOUT] [--profile FILE]
//               [--start FILE] [--report out.json] [--html out.html] [thresholds …]
// The pre-flight check (SPEC §6): replays the trajectory on the robot in MuJoCo (an MMM motion —
// seed text with --from mmm, KIT XML, BVH or a scenario .json — is converted with f2 first) and
// runs every check. Exit 0 pass, 1 fail, 2 usage/input error; on an input error nothing is
// written, and each report is written atomically.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <optional>

#include "check_args.hpp"
#include "command.hpp"
#include "mmmsim/converters/robot_motion.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/validate/check_on_robot.hpp"
#include "mmmsim/validate/report.hpp"
#include "report_pictures.hpp"

namespace mmmsim::cli {
namespace {

struct CheckCommandArgs {
  std::string motion, robot = "armar3", model, from, report, html;
  CheckArgs check;
  bool no_picture = false;
  int worst = 5;
};

int runCheck(const CLI::App& sub, const CheckCommandArgs& a) {
  // Everything that can fail on input happens before anything is written.
  std::vector<std::filesystem::path> inputs = checkInputs(a.check);
  inputs.push_back(a.motion);
  if (!a.model.empty()) inputs.push_back(a.model);
  for (const std::string& out : {a.report, a.html})
    if (!out.empty()) ensureNotAnInput(out, inputs);
  if (!a.report.empty() && a.report == a.html) throw UsageError("--report and --html name the same file");
  if (!a.model.empty() && sub.count("--robot")) throw UsageError("give either --robot or --model");
  const auto robot = a.model.empty() ? validate::robotByName(a.robot) : validate::robotFromMjcfFile(a.model);

  std::string read_as;
  const Motion source = readCheckInput(a.motion, a.from, robot->layout, read_as);
  const Motion motion = converters::motionOnRobot(source, robot->layout, robot->description ? &*robot->description : nullptr, robot->name);
  const validate::RobotCheck checked = validate::checkOnRobot(robot, motion, checkSettings(sub, a.check, *robot));
  const validate::CheckInput input = checked.input();
  const validate::CheckResult& result = checked.result;
  const validate::ReportInfo info{robot->name, a.motion, read_as == robot->layout->name() ? "" : read_as, MMMSIM_VERSION};

  // Build every output in memory first, then write (each file atomically, both or neither).
  std::string json, html;
  if (!a.report.empty()) json = validate::reportJson(result, input, info).dump(2) + "\n";
  if (!a.html.empty()) {
    validate::WorstFramePicture picture{std::nullopt, "not rendered (--no-picture)"};
    if (!a.no_picture) picture = worstFramePicture(result, input);
    html = validate::formatReportHtml(result, input, info, picture.png, picture.caption);
  }
  std::cout << validate::formatSummary(result, input, info, static_cast<size_t>(std::max(0, a.worst)));
  writeFilesAtomically({{a.report, json}, {a.html, html}});
  return result.pass ? 0 : 1;
}

}  // namespace

void registerCheck(CLI::App& app) {
  auto a = std::make_shared<CheckCommandArgs>();
  CLI::App* sub = app.add_subcommand("check", "Pre-flight check of a trajectory on a robot in MuJoCo (exit 0 pass, 1 fail, 2 input error)");
  sub->add_option("MOTION", a->motion,
                  "the trajectory: seed text format (the robot's layout, or --from mmm), KIT MMM XML or BVH (MMM), "
                  "or a scenario .json (its MMM keyframes)")
      ->required();
  sub->add_option("--robot", a->robot, "robot: armar3")->capture_default_str();
  sub->add_option("--model", a->model, "check on any MJCF model instead (its hinge/slide joints in qpos order are the layout)");
  sub->add_option("--from", a->from, "layout of a text MOTION when it is not the robot's: mmm (converted with f2 on the fly)");
  sub->add_option("--report", a->report, "write the JSON report (docs/report_schema.md) here");
  sub->add_option("--html", a->html, "write the self-contained HTML report here");
  addCheckOptions(sub, a->check);
  sub->add_flag("--no-picture", a->no_picture, "HTML report without the rendered worst frame");
  sub->add_option("--worst", a->worst, "worst offenders to list on stdout")->capture_default_str();
  addCommand(app, sub, [sub, a] { return runCheck(*sub, *a); });
}

}  // namespace mmmsim::cli
