#pragma once
// What the HTML report's picture of the worst frame shows: the robot's state at the worst
// violation (between frames too), the offending geoms (for a joint finding: the geoms of the
// bodies that joint moves) and a caption. Pure data: the caller renders it (the CLI with
// render::renderPosesPng), so the safety gate itself needs no OpenGL. Never affects the verdict.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "mmmsim/validate/run_checks.hpp"

namespace mmmsim::validate {

struct WorstFramePicture {
  std::optional<std::string> png;  ///< PNG bytes, when rendering worked
  std::string caption;             ///< what is shown, or why there is no picture
};

struct WorstFrameScene {
  Eigen::VectorXd qpos;         ///< the model's whole qpos at the worst state (MuJoCo units)
  std::vector<int> hot_geoms;   ///< the offending geoms
  std::string caption;          ///< what and when, e.g. "Hand_R_col / Head_col: distance −21.7 mm at frame 400"
};

/// The violation the picture shows: the deepest SELF_COLLISION, else the worst finding about a
/// joint or (legged robots) a ground finding (GROUND_PENETRATION: the geom and the floor;
/// FOOT_SKATING: the foot; FLOATING, BALANCE: both feet); nullptr when there is none (a pass, or only
/// timestamp / non-finite findings).
const Violation* violationToPicture(const CheckResult& result);

/// The scene of violationToPicture(result); nullopt (and `why_not`, when given) when there is no
/// pose to show.
std::optional<WorstFrameScene> worstFrameScene(const CheckResult& result, const CheckInput& input, std::string* why_not = nullptr);

/// Geoms of `body` and of every body below it.
std::vector<int> geomsBelow(const mjModel& model, int body);

}  // namespace mmmsim::validate
