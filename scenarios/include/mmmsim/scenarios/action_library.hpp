#pragma once
// The labelled action library for recognition: keyframe actions (the check scenarios of
// scenarios/data by their names, and scenarios/actions: salute, drink, arms_up) synthesised with
// minimum jerk under random variation — subject height, speed, amplitude, side, measurement noise.
// Deterministic for a seed. Lives here, above recognition/, because it reads scenario files.
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "mmmsim/core/min_jerk.hpp"
#include "mmmsim/core/motion.hpp"

namespace mmmsim::scenarios {

/// One action: its class name and its resolved MMM keyframes (rad; the first is the rest pose).
struct Action {
  std::string name;
  std::vector<Keyframe> keyframes;
};

/// Every scenario file (*.json) in `dirs`, as actions named by their scenario name, sorted by name.
/// Throws InputError for a bad file, a motion_file scenario or a name given twice.
std::vector<Action> loadActions(const std::vector<std::filesystem::path>& dirs);

/// How one variant differs from its action.
struct ActionVariation {
  double height_m = 1.75;   ///< subject height: the root stands at 0.530 H
  double speed = 1;         ///< time scale: keyframe times divided by it
  double amplitude = 1;     ///< keyframes' deviation from the rest pose scaled by it
  bool mirrored = false;    ///< left and right exchanged (recognition::mirrorMmm)
  double noise_rad = 0;     ///< σ of white noise added to every rotation, every frame
  double rest_before_s = 0, rest_after_s = 0;  ///< rest pose held before and after
  double rate_hz = 30;
};

/// The variant's MMM motion (timestamps from 0). `rng` draws the noise.
Motion actionVariant(const Action& action, const ActionVariation& variation, std::mt19937_64& rng);

/// Ranges the library draws from (uniformly; mirrored with probability ½).
struct LibraryOptions {
  int per_class = 30;
  std::uint64_t seed = 1;
  double height_min_m = 1.5, height_max_m = 2.0;
  double speed_min = 0.6, speed_max = 1.6;
  double amplitude_min = 0.75, amplitude_max = 1.25;
  double noise_max_rad = 0.025;
  double rest_max_s = 0.4;
  double rate_hz = 30;
};

struct LibraryItem {
  std::string file;  ///< "<action>_<k>.txt"
  std::string label;
  ActionVariation variation;
  Motion motion;
};

/// per_class variants of every action.
std::vector<LibraryItem> generateActionLibrary(const std::vector<Action>& actions, const LibraryOptions& options);

/// Writes the items (seed text format, values rounded to 1e-6), labels.json (file → class) and
/// variations.json into `dir` (created), all or none.
void writeActionLibrary(const std::vector<LibraryItem>& items, const LibraryOptions& options, const std::filesystem::path& dir);

}  // namespace mmmsim::scenarios
