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

#include "command.hpp"
#include "format_io.hpp"
#include "layouts.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/scenarios/scenario.hpp"
#include "mmmsim/validate/report.hpp"
#include "mmmsim/validate/robot.hpp"
#include "mmmsim/validate/worst_frame.hpp"

namespace mmmsim::cli {
namespace {

struct CheckArgs {
  std::string motion, robot = "armar3", model, from, profile, start, report, html;
  validate::CheckOptions check;
  bool no_between = false, no_picture = false;
  int worst = 5;
};

/// The motion as given (before conversion) and the layout name it was read in.
Motion readInput(const CheckArgs& a, const validate::Robot& robot, std::string& read_as) {
  const std::filesystem::path path = a.motion;
  const std::string ext = path.extension().string();
  if (ext == ".json") {  // a scenario: its minimum-jerk keyframes
    const scenarios::Scenario s = scenarios::loadScenario(path, mmmLayout());
    read_as = s.layout;
    return scenarios::scenarioMotion(s, mmmLayout());
  }
  if (ext == ".xml" || ext == ".bvh") {  // KIT MMM XML and BVH hold MMM motions
    if (!a.from.empty() && a.from != "mmm") throw UsageError(a.motion + " is an MMM motion; --from " + a.from + " does not apply");
    read_as = "mmm";
    return readMotionAny(path, MotionFormat::Auto);
  }
  read_as = a.from.empty() ? robot.layout->name() : a.from;
  const LayoutPtr layout = read_as == robot.layout->name() ? robot.layout : layoutByName(read_as);
  return readMotionText(path, layout);
}

int runCheck(const CLI::App& sub, const CheckArgs& a) {
  // Everything that can fail on input happens before anything is written.
  std::vector<std::filesystem::path> inputs{a.motion};
  for (const std::string& p : {a.profile, a.start, a.model})
    if (!p.empty()) inputs.push_back(p);
  for (const std::string& out : {a.report, a.html})
    if (!out.empty()) ensureNotAnInput(out, inputs);
  if (!a.report.empty() && a.report == a.html) throw UsageError("--report and --html name the same file");
  if (!a.model.empty() && sub.count("--robot")) throw UsageError("give either --robot or --model");
  const auto robot = a.model.empty() ? validate::robotByName(a.robot) : validate::robotFromMjcfFile(a.model);

  std::string read_as;
  const Motion source = readInput(a, *robot, read_as);
  const Motion motion = validate::motionForRobot(*robot, source);
  const validate::Trajectory trajectory = validate::bindTrajectory(robot->model, motion);
  std::optional<models::RobotProfile> profile;
  if (!a.profile.empty()) profile = models::RobotProfile::load(a.profile);
  validate::Limits limits = validate::robotLimits(*robot, trajectory, profile ? &*profile : nullptr);
  if (sub.count("--margin"))  // an explicit flag beats the profile's per-joint margins
    for (validate::JointLimit& l : limits.joint) l.margin.reset();
  validate::CheckOptions options = a.check;
  options.check_between_frames = !a.no_between;
  if (!a.start.empty()) {
    const Motion start = readMotionText(a.start, robot->layout);
    options.start_state = validate::bindTrajectory(robot->model, start).q.row(0).transpose();
  }

  const validate::CheckInput input{robot->model.get(), &trajectory, &limits, &options};
  const validate::CheckResult result = validate::check(input);
  const validate::ReportInfo info{robot->name, a.motion, read_as == robot->layout->name() ? "" : read_as, MMMSIM_VERSION};

  // Build every output in memory first, then write (each file atomically).
  std::string json, html;
  if (!a.report.empty()) json = validate::reportJson(result, input, info).dump(2) + "\n";
  if (!a.html.empty()) {
    validate::WorstFramePicture picture{std::nullopt, "not rendered (--no-picture)"};
    if (!a.no_picture) picture = validate::renderWorstFrame(result, input);
    html = validate::formatReportHtml(result, input, info, picture.png, picture.caption);
  }
  std::cout << validate::formatSummary(result, input, info, static_cast<size_t>(std::max(0, a.worst)));
  if (!a.report.empty()) writeFileAtomically(a.report, json);
  if (!a.html.empty()) {
    try {
      writeFileAtomically(a.html, html);
    } catch (...) {
      if (!a.report.empty()) std::filesystem::remove(a.report);  // both or neither
      throw;
    }
  }
  return result.pass ? 0 : 1;
}

}  // namespace

void registerCheck(CLI::App& app) {
  auto a = std::make_shared<CheckArgs>();
  CLI::App* sub = app.add_subcommand("check", "Pre-flight check of a trajectory on a robot in MuJoCo (exit 0 pass, 1 fail, 2 input error)");
  sub->add_option("MOTION", a->motion,
                  "the trajectory: seed text format (the robot's layout, or --from mmm), KIT MMM XML or BVH (MMM), "
                  "or a scenario .json (its MMM keyframes)")
      ->required();
  sub->add_option("--robot", a->robot, "robot: armar3")->capture_default_str();
  sub->add_option("--model", a->model, "check on any MJCF model instead (its hinge/slide joints in qpos order are the layout)");
  sub->add_option("--from", a->from, "layout of a text MOTION when it is not the robot's: mmm (converted with f2 on the fly)");
  sub->add_option("--profile", a->profile, "robot profile JSON (velocity, acceleration, torque limits, ranges, margins)");
  sub->add_option("--start", a->start, "the robot's current state (first frame of this text file, robot layout): START_STATE");
  sub->add_option("--report", a->report, "write the JSON report (docs/report_schema.md) here");
  sub->add_option("--html", a->html, "write the self-contained HTML report here");
  sub->add_option("--margin", a->check.limit_margin_rad, "JOINT_LIMIT margin [rad; m for slides] (default: the profile's, else 0.005)");
  sub->add_option("--jump", a->check.jump_rad, "JUMP threshold between frames [rad; m for slides]")->capture_default_str();
  sub->add_option("--clearance", a->check.clearance_mm, "SELF_COLLISION clearance [mm]")->capture_default_str();
  sub->add_option("--collision-step", a->check.collision_step_rad, "largest joint motion between collision-checked states [rad]")
      ->capture_default_str();
  sub->add_option("--start-tolerance", a->check.start_tolerance_rad, "START_STATE tolerance [rad]")->capture_default_str();
  sub->add_option("--timestamp-tolerance", a->check.timestamp_tolerance, "TIMESTAMP: allowed deviation from the median step (fraction)")
      ->capture_default_str();
  sub->add_flag("--no-between-frames", a->no_between, "check collisions only at the frames (lets fast motions tunnel; not recommended)");
  sub->add_flag("--no-picture", a->no_picture, "HTML report without the rendered worst frame");
  sub->add_option("--worst", a->worst, "worst offenders to list on stdout")->capture_default_str();
  addCommand(app, sub, [sub, a] { return runCheck(*sub, *a); });
}

}  // namespace mmmsim::cli
