#pragma once
// A generated evaluation suite of stereo scenes for the tracker: subjects, clothing, placement,
// light, noise and motion drawn from a seed, the motion either a window of a real capture or the
// keyframe motion of a hand-made scene. The result is ordinary stereo scenario JSON (the format
// of scenarios/stereo/, parsed by sim/render), so every scene can be rendered, inspected and
// re-run on its own. Deterministic per seed on every platform (own uniform draws, no
// std::*_distribution).
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mmmsim::scenarios {

/// A real capture the suite may cut windows from (any format `mmmsim render` reads).
struct SuiteCapture {
  std::filesystem::path file;  ///< absolute, so the scene files work from any folder
  std::string name;            ///< short name for scene names ("kitml_00001")
  double duration_s = 0;       ///< length of the capture
  /// Largest horizontal distance of the root from its mean position over the capture (m): a
  /// walking clip's centre is placed at least this much beyond the nearest distance.
  double path_extent_m = 0;
};

/// A hand-made stereo scene whose keyframe motion the suite may reuse.
struct SuiteKeyframeScene {
  std::string name;
  nlohmann::ordered_json motion;  ///< the scene's "motion" object (keyframes)
};

struct SuiteOptions {
  int count = 40;
  std::uint64_t seed = 1;
  std::vector<SuiteCapture> captures;
  std::vector<SuiteKeyframeScene> keyframe_scenes;
  double real_share = 0.5;                        ///< share of scenes with captured motion (rounded)
  double clip_min_s = 3.0, clip_max_s = 6.0;      ///< window length of a captured clip
  double height_min_m = 1.50, height_max_m = 2.00;
  double distance_min_m = 1.8, distance_max_m = 3.2;  ///< subject from the robot, along −y
  double yaw_max_deg = 25;                         ///< turn away from facing the robot
  double noise_max = 5;                            ///< image noise σ, 8-bit grey levels
};

struct SuiteScene {
  std::string name;
  std::string motion_source;  ///< "capture:<name>" or "keyframes:<scene>"
  nlohmann::ordered_json scenario;
};

/// Draws `count` scenes. Throws std::invalid_argument when there is nothing to draw motion from
/// (no captures and no keyframe scenes) or a range is empty.
std::vector<SuiteScene> drawStereoSuite(const SuiteOptions& options);

/// Reads the "motion" of every keyframe stereo scene in `dir` (*.json; scenes with a motion file
/// are skipped). Throws InputError naming the file for a file that is not JSON.
std::vector<SuiteKeyframeScene> keyframeScenesIn(const std::filesystem::path& dir);

}  // namespace mmmsim::scenarios
