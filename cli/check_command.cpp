#include "check_command.hpp"

#include "mmmsim/converters/robot_motion.hpp"
#include "mmmsim/core/error.hpp"
#include "report_pictures.hpp"

namespace mmmsim::cli {

void addCheckCommandOptions(CLI::App* sub, CheckCommandArgs& a) {
  sub->add_option("--robot", a.robot, "robot: armar3, g1 (needs --robot-mjcf), or a robot definition .json (models/README.md)")
      ->capture_default_str();
  sub->add_option("--robot-mjcf", a.robot_mjcf, "the MJCF of a robot given by a definition (G1: its scene.xml, with floor and contact pairs)");
  sub->add_option("--model", a.model, "check on any MJCF model instead (its hinge/slide joints in qpos order are the layout)");
  sub->add_option("--from", a.from, "layout of a text MOTION when it is not the robot's: mmm (converted with f2 on the fly)");
  addCheckOptions(sub, a.check);
  sub->add_flag("--no-picture", a.no_picture, "HTML report without the rendered worst frame");
  sub->add_option("--worst", a.worst, "worst offenders to list on stdout")->capture_default_str();
}

std::shared_ptr<const validate::Robot> checkCommandRobot(const CLI::App& sub, const CheckCommandArgs& a) {
  if (!a.model.empty() && sub.count("--robot")) throw UsageError("give either --robot or --model");
  if (!a.model.empty()) {
    if (!a.robot_mjcf.empty()) throw UsageError("--robot-mjcf goes with --robot NAME, not with --model");
    return validate::robotFromMjcfFile(a.model);
  }
  return validate::robotByNameAndMjcf(a.robot, a.robot_mjcf);
}

CheckOutcome checkMotionFile(const CLI::App& sub, const CheckCommandArgs& a, const std::shared_ptr<const validate::Robot>& robot,
                             bool want_json, bool want_html, bool collect_warnings) {
  CheckOutcome o;
  std::string read_as;
  const Motion source = readCheckInput(a.motion, a.from, robot->layout, read_as, collect_warnings ? &o.warnings : nullptr);
  const Motion motion = converters::motionOnRobot(source, robot->layout, robot->description ? &*robot->description : nullptr, robot->name);
  o.checked = std::make_unique<validate::RobotCheck>(validate::checkOnRobot(robot, motion, checkSettings(sub, a.check, *robot)));
  const validate::CheckInput input = o.checked->input();
  const validate::CheckResult& result = o.checked->result;
  o.info = validate::ReportInfo{robot->name, a.motion, read_as == robot->layout->name() ? "" : read_as, MMMSIM_VERSION};
  if (want_json) o.json = validate::reportJson(result, input, o.info).dump(2) + "\n";
  if (want_html) {
    validate::WorstFramePicture picture{std::nullopt, "not rendered (--no-picture)"};
    if (!a.no_picture) picture = worstFramePicture(result, input);
    o.html = validate::formatReportHtml(result, input, o.info, picture.png, picture.caption);
  }
  o.summary = validate::formatSummary(result, input, o.info, static_cast<size_t>(std::max(0, a.worst)));
  return o;
}

}  // namespace mmmsim::cli
