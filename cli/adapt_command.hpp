#pragma once
// `mmmsim adapt` as a function: its options, one human motion → the adapted trajectory and the
// report contents, written by nobody. The single command writes them; `batch adapt` calls the
// same function per item.
#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "check_args.hpp"
#include "mmmsim/validate/adapt/adapt_report.hpp"

namespace mmmsim::cli {

struct AdaptArgs {
  std::string motion, out, robot = "armar3", robot_mjcf, report, html, timing = "stretch";
  std::optional<double> height_m;  ///< MMM body height (robots by definition); default: the file's, else 1.75 m
  CheckArgs check;
  double filter_hz = 6.0, buffer_mm = 2.0;
  int filter_order = 4, max_rounds = adapt::AdaptOptions{}.max_rounds;
  bool no_retarget = false, no_picture = false;
};

/// --robot, --robot-mjcf, --height, --timing, --filter-hz, --filter-order, --buffer, --max-rounds, --no-retarget,
/// --no-picture and the check thresholds (not MOTION, --out, --report, --html).
void addAdaptOptions(CLI::App* sub, AdaptArgs& args);

/// The robot (compiled once per process: validate::robotByName memoises).
std::shared_ptr<const validate::Robot> adaptCommandRobot(const AdaptArgs& args);

struct AdaptOutcome {
  adapt::AdaptResult result;
  std::string trajectory;    ///< the output in the seed's text format, when it passes (else empty)
  std::string json, html;    ///< reports when asked for
  std::string summary;       ///< what `adapt` prints
  int exit_code() const { return result.pass ? 0 : 1; }
};

/// Reads args.motion, adapts it for `robot` and builds the outputs asked for. Throws UsageError /
/// InputError for what `adapt` exits 2 on; writes nothing.
AdaptOutcome adaptMotionFile(const CLI::App& sub, const AdaptArgs& args, const std::shared_ptr<const validate::Robot>& robot, bool want_json,
                             bool want_html);

}  // namespace mmmsim::cli
