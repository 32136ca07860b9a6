#pragma once
// `mmmsim check` as a function: its options, and one motion file → verdict, summary text and the
// report contents, written by nobody. The single command prints and writes them; `batch check`
// calls the same function per item (cli/cmd_batch.cpp). One implementation.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "check_args.hpp"
#include "mmmsim/validate/check_on_robot.hpp"
#include "mmmsim/validate/report.hpp"

namespace mmmsim::cli {

struct CheckCommandArgs {
  std::string motion, robot = "armar3", robot_mjcf, model, from, report, html;
  CheckArgs check;
  bool no_picture = false;
  int worst = 5;
};

/// --robot, --robot-mjcf, --model, --from, the thresholds (addCheckOptions), --no-picture, --worst: what
/// `check` and `batch check` share (MOTION, --report and --html are the single command's).
void addCheckCommandOptions(CLI::App* sub, CheckCommandArgs& args);

/// The robot the options name (compiled once per process: validate::robotByName memoises; an
/// --model file is compiled per call, so batch calls this once). UsageError for both given.
std::shared_ptr<const validate::Robot> checkCommandRobot(const CLI::App& sub, const CheckCommandArgs& args);

/// What checking one motion made. `checked` is heap-held: its input() points into it.
struct CheckOutcome {
  std::unique_ptr<validate::RobotCheck> checked;
  validate::ReportInfo info;
  std::string summary;            ///< what `check` prints on stdout
  std::string json, html;         ///< report contents when asked for (else empty)
  std::vector<std::string> warnings;  ///< reading the motion (dropped joints, units, …), when collected
  int exit_code() const { return checked->result.pass ? 0 : 1; }
};

/// Reads args.motion, brings it onto `robot`, checks it and builds the reports asked for
/// (`want_json`, `want_html`; the HTML's picture unless args.no_picture). Reading warnings go to
/// stderr as they come, or into `warnings` with `collect_warnings`. Throws InputError /
/// UsageError for what the single command exits 2 on; writes nothing.
CheckOutcome checkMotionFile(const CLI::App& sub, const CheckCommandArgs& args, const std::shared_ptr<const validate::Robot>& robot,
                             bool want_json, bool want_html, bool collect_warnings = false);

}  // namespace mmmsim::cli
