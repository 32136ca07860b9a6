#pragma once
// `mmmsim convert` as a function: its options and one conversion IN → OUT. The single command
// prints and writes the flags; `batch convert` calls the same function per item. One implementation.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace mmmsim::cli {

struct ConvertOptions {
  std::string from, to, input, output;
  std::string side = "right";
  std::string torso;          // task6d: MMM motion giving the torso pose
  std::string euler = "ZYX";  // task6d: Euler convention of the hand orientation
  bool clamp = false;         // armar3: clamp to the joint ranges (reported)
  std::string flags;          // JSON file for per-frame notes
  std::string profile;        // armar3: robot profile overriding ranges
  std::string bvh_mapping;    // bvh: skeleton mapping (built-in name or JSON); empty = detect
  std::string bvh_unit;       // bvh: length unit of the file
  std::string robot_mjcf;     // --to a robot definition (g1, my_robot.json): its MJCF (G1: scene.xml)
  bool balance = false;       // --to a robot definition: the balance correction of the pelvis path
  std::optional<double> height_m, mass_kg;  // MMM body; default: the input's (KIT, BVH) or 1.75 m / 70 kg
};

/// --from, --to and every conversion option (not IN, OUT, --flags: the single command's).
void addConvertOptions(CLI::App* sub, ConvertOptions& options);

struct ConvertOutcome {
  nlohmann::ordered_json flags;       ///< the --flags document (docs: cli/README.md)
  std::string summary;                ///< the line `convert` prints
  std::vector<std::string> warnings;  ///< "FILE: what" from reading and writing
  int frames = 0, marked = 0, clamped = 0;
};

/// Validates the options, reads options.input, writes options.output (atomically) and returns
/// the notes; the flags file is the caller's to write. UsageError / InputError as `convert`.
ConvertOutcome convertMotionFile(const ConvertOptions& options);

}  // namespace mmmsim::cli
