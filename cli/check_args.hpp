#pragma once
// What `check` and `adapt` share on the command line: the checker's thresholds, the profile and
// start state, and reading MOTION in any format the checker accepts. One place, so that adapt's
// output passes `check` with exactly the settings the user gave both.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "mmmsim/core/motion.hpp"
#include "mmmsim/validate/check_on_robot.hpp"

namespace mmmsim::cli {

struct CheckArgs {
  validate::CheckOptions thresholds;
  std::string profile, start;
  bool no_between = false;
};

/// --profile, --start, --margin, --margin-m, --jump, --jump-m, --clearance, --collision-step,
/// --start-tolerance, --timestamp-tolerance, --dynamics, --no-between-frames.
void addCheckOptions(CLI::App* sub, CheckArgs& args);

/// The settings for validate::checkOnRobot (profile and start state read here; InputError for
/// bad files). `sub` tells whether a margin was given explicitly (it then beats the profile's).
validate::RobotCheckSettings checkSettings(const CLI::App& sub, const CheckArgs& args, const validate::Robot& robot);


/// The input files `args` names (for ensureNotAnInput).
std::vector<std::filesystem::path> checkInputs(const CheckArgs& args);

/// MOTION as the checker reads it: a scenario .json (its MMM keyframes), KIT MMM XML or BVH
/// (MMM), or the seed's text format in layout `from` (a layout name; empty: `default_layout`).
/// `read_as` receives the layout name. A C3D file is refused with a pointer to `mmmsim fit`.
/// Reading warnings go to `warnings` when given, else to stderr ("mmmsim: warning: …").
/// `source_height_m` receives the subject height the file states (KIT MMM XML, a scenario), if any.
Motion readCheckInput(const std::string& path, const std::string& from, const LayoutPtr& default_layout, std::string& read_as,
                      std::vector<std::string>* warnings = nullptr, std::optional<double>* source_height_m = nullptr);

}  // namespace mmmsim::cli
