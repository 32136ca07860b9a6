#pragma once
// `mmmsim score` as a function: its options, one motion → the converter score and its JSON.
// The single command prints; `batch score` calls the same functions per item.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "mmmsim/core/body_height.hpp"
#include "mmmsim/validate/converter_score.hpp"

namespace mmmsim::cli {

struct ScoreOptions {
  std::string from = "mmm", to = "armar3", motion, profile;
  std::string robot_mjcf;            ///< --to a robot definition (g1, ROBOT.json): its MJCF
  std::optional<double> mmm_height;  ///< --height given (robots by definition: else the file's, else 1.75 m)
  bool json = false, per_frame = false, clamp = false;
  double height_m = kDefaultBodyHeight_m, mass_kg = 70.0;
};

/// --from, --to, --robot-mjcf, --per-frame, --clamp, --profile, --height, --mass (not MOTION, --json).
void addScoreOptions(CLI::App* sub, ScoreOptions& options);

/// Reads options.motion (MMM: seed text, KIT MMM XML, BVH or a scenario) and scores f2 on it
/// (--to armar3) or the generic retargeting (--to a robot definition, with --robot-mjcf). UsageError / InputError as `score`.
validate::ConverterScore scoreMotionFile(const ScoreOptions& options);

/// The `score --json` document (docs/score.md).
nlohmann::ordered_json scoreJson(const validate::ConverterScore& score, const ScoreOptions& options);

}  // namespace mmmsim::cli
