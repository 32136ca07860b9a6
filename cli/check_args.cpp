#include "check_args.hpp"

#include <iostream>

#include "mmmsim/converters/motion_io.hpp"
#include "mmmsim/converters/layout_names.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/scenarios/scenario.hpp"

namespace mmmsim::cli {
using namespace mmmsim::converters;  // motion_io, layout_names

void addCheckOptions(CLI::App* sub, CheckArgs& a) {
  validate::CheckOptions& c = a.thresholds;
  sub->add_option("--profile", a.profile, "robot profile JSON (velocity, acceleration, torque limits, ranges, margins)");
  sub->add_option("--start", a.start, "the robot's current state (first frame of this text file, robot layout): START_STATE");
  sub->add_option("--margin", c.limit_margin_rad, "JOINT_LIMIT margin of hinges [rad] (default: the profile's, else 0.005)");
  sub->add_option("--margin-m", c.limit_margin_m, "JOINT_LIMIT margin of slides (the platform) [m] (default: the profile's, else 0.005)");
  sub->add_option("--jump", c.jump_rad, "JUMP threshold of hinges between frames [rad]")->capture_default_str();
  sub->add_option("--jump-m", c.jump_m, "JUMP threshold of slides between frames [m]")->capture_default_str();
  sub->add_option("--clearance", c.clearance_mm, "SELF_COLLISION clearance [mm]")->capture_default_str();
  sub->add_option("--collision-step", c.collision_step_rad, "largest joint motion between collision-checked states [rad]")->capture_default_str();
  sub->add_option("--start-tolerance", c.start_tolerance_rad, "START_STATE tolerance [rad]")->capture_default_str();
  sub->add_option("--timestamp-tolerance", c.timestamp_tolerance, "TIMESTAMP: allowed deviation from the median step (fraction)")
      ->capture_default_str();
  sub->add_flag("--dynamics", c.dynamics,
                "also TORQUE_LIMIT (inverse dynamics against the torque limits) and, for legged robots, BALANCE (centre of pressure "
                "inside the support polygon, no pulling, friction); validate/README.md");
  sub->add_flag("--no-between-frames", a.no_between, "check collisions only at the frames (lets fast motions tunnel; not recommended)");
}

validate::RobotCheckSettings checkSettings(const CLI::App& sub, const CheckArgs& a, const validate::Robot& robot) {
  validate::RobotCheckSettings s;
  s.options = a.thresholds;
  s.options.check_between_frames = !a.no_between;
  if (!a.profile.empty()) s.profile = models::RobotProfile::load(a.profile);
  s.margin_overrides_profile = sub.count("--margin") + sub.count("--margin-m") > 0;
  if (!a.start.empty()) s.start = readMotionText(a.start, robot.layout);
  return s;
}

std::vector<std::filesystem::path> checkInputs(const CheckArgs& a) {
  std::vector<std::filesystem::path> inputs;
  for (const std::string& p : {a.profile, a.start})
    if (!p.empty()) inputs.push_back(p);
  return inputs;
}

Motion readCheckInput(const std::string& path_text, const std::string& from, const LayoutPtr& default_layout, std::string& read_as,
                      std::vector<std::string>* warnings, std::optional<double>* source_height_m) {
  const std::filesystem::path path = path_text;
  std::string ext = path.extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext == ".json") {  // a scenario: its minimum-jerk keyframes
    const scenarios::Scenario s = scenarios::loadScenario(path, mmmLayout());
    read_as = s.layout;
    if (source_height_m) *source_height_m = s.subject_height_mm * 1e-3;
    return scenarios::scenarioMotion(s, mmmLayout());
  }
  if (ext == ".c3d") throw UsageError(path_text + " holds marker trajectories: fit the MMM to them first (mmmsim fit " + path_text + " --markerset … --out M.txt)");
  if (ext == ".xml" || ext == ".bvh") {  // KIT MMM XML and BVH hold MMM motions
    if (!from.empty() && from != "mmm") throw UsageError(path_text + " is an MMM motion; --from " + from + " does not apply");
    read_as = "mmm";
    MotionRead r = readMotionAnyDetailed(path, MotionFormat::Auto);
    if (warnings) warnings->insert(warnings->end(), r.warnings.begin(), r.warnings.end());
    else
      for (const std::string& w : r.warnings) std::cerr << "mmmsim: warning: " << w << "\n";
    if (source_height_m) *source_height_m = r.height_m;
    return std::move(r.motion);
  }
  read_as = from.empty() ? default_layout->name() : from;
  return readMotionText(path, read_as == default_layout->name() ? default_layout : layoutByName(read_as));
}

}  // namespace mmmsim::cli
