#pragma once
// A recognition model: the feature converter's options, the method, and templates (feature
// trajectories of a fixed length, each with its class). Two methods:
// - DtwNearestNeighbour: every training motion is a template; a motion gets the class of its
//   nearest template by banded DTW (LB_Keogh pruning, early abandoning);
// - DtwBarycentre: one template per class, the DTW barycentre (DBA, Petitjean et al. 2011) of the
//   class's training motions, started from the class medoid; the nearest barycentre wins.
// Saved as versioned JSON (format "mmmsim-recognition-model", version kModelVersion).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mmmsim/recognition/dtw.hpp"
#include "mmmsim/recognition/features.hpp"

namespace mmmsim::recognition {

inline constexpr int kModelVersion = 1;

enum class Method { DtwNearestNeighbour, DtwBarycentre };
/// "dtw" / "dba"; throws UsageError for anything else.
Method methodByName(const std::string& name);
const char* methodName(Method method);

struct RecognizerOptions {
  Method method = Method::DtwNearestNeighbour;
  FeatureOptions features;
  int length = 40;             ///< frames every trajectory is resampled to (uniform time scaling) before DTW
  double band = 0.15;          ///< Sakoe–Chiba band half-width as a fraction of `length`
  bool mirror_invariant = true;  ///< canonical side: the arm that moves more is made the right one
  int dba_iterations = 8;

  int bandFrames() const;
};

struct Template {
  std::string label;
  std::string source;      ///< training file it came from (NN) or "barycentre of N"
  double duration_s = 0;   ///< of the training motion (NN) or the class mean (DBA)
  FrameMatrix values;      ///< length × dims, canonical side
  Envelope env;            ///< of `values` over the band (not saved; rebuilt on load)
};

struct Model {
  RecognizerOptions options;
  std::vector<std::string> points;   ///< feature points, in column order
  std::vector<double> point_weights; ///< one per point
  std::vector<std::string> classes;  ///< sorted
  std::vector<Template> templates;
  double reject_score = 0;           ///< a score above this is "no action" in online mode (body heights)
  double min_duration_s = 0, max_duration_s = 0;  ///< of the training motions

  /// One weight per feature dimension: its point's weight, normalised so that the point weights
  /// sum to 1 (√(DTW / length) is then a weighted RMS point distance in body heights).
  std::vector<double> dimWeights() const;
};

/// One labelled training motion (MMM layout).
struct LabelledMotion {
  Motion motion;
  std::string label;
  std::string source;
};

/// Trains a model. Throws InputError when there is no motion, a motion is not usable, or (DBA) a
/// class has no motion. Deterministic.
Model train(const std::vector<LabelledMotion>& motions, const RecognizerOptions& options);

nlohmann::json modelToJson(const Model& model);
/// Throws InputError naming `source` for another format, an unknown version, missing fields or
/// inconsistent sizes.
Model modelFromJson(const nlohmann::json& j, const std::string& source);
Model readModel(const std::filesystem::path& path);
void writeModel(const std::filesystem::path& path, const Model& model);

/// Fixed-length, canonical-side trajectory of a feature sequence as the model compares them;
/// `mirrored` says whether the sequence was mirrored to put its more active arm on the right.
FrameMatrix canonicalTrajectory(const FeatureSequence& features, const RecognizerOptions& options, bool* mirrored = nullptr);

}  // namespace mmmsim::recognition
