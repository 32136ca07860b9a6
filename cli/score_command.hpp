#pragma once
// `mmmsim score` as a function: its options, one motion → the converter score and its JSON.
// The single command prints; `batch score` calls the same functions per item.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "mmmsim/core/body_height.hpp"
#include "mmmsim/validate/converter_score.hpp"

namespace mmmsim::cli {

struct ScoreOptions {
  std::string from = "mmm", to = "armar3", motion, profile;
  bool json = false, per_frame = false, clamp = false;
  double height_m = kDefaultBodyHeight_m, mass_kg = 70.0;
};

/// --from, --to, --per-frame, --clamp, --profile, --height, --mass (not MOTION, --json).
void addScoreOptions(CLI::App* sub, ScoreOptions& options);

/// Reads options.motion (seed text, MMM layout) and scores f2 on it. UsageError / InputError as `score`.
validate::ConverterScore scoreMotionFile(const ScoreOptions& options);

/// The `score --json` document (docs/score.md).
nlohmann::ordered_json scoreJson(const validate::ConverterScore& score, const ScoreOptions& options);

}  // namespace mmmsim::cli
