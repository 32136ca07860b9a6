#pragma once
// The allowed-collision list (SPEC §4, like MoveIt's setup assistant): body pairs that are
// adjacent (parent/child, after skipping welded bodies), in contact in the zero pose (or the
// given reference pose), or in contact in ≥ threshold of N seeded random in-limit configurations
// are excluded; every other pair of bodies with collision geoms is checked.
#include <cstdint>
#include <string>
#include <vector>

#include "mmmsim/models/model_description.hpp"

namespace mmmsim::models {

struct AcmOptions {
  int samples = 2000;               ///< N random configurations, uniform in the joint ranges
  std::uint64_t seed = 20070410;    ///< sampling seed
  double always_fraction = 0.95;    ///< exclude when in contact in ≥ this fraction of samples
  double unlimited_range = 3.14159265358979323846;  ///< ± range sampled for unlimited hinges [rad]
  double unlimited_slide_m = 0.0;   ///< ± range sampled for unlimited slides [m] (0: stay at 0)
};

enum class ExcludeReason { Adjacent, ZeroPose, Always };

struct AcmEntry {
  std::string body1, body2;
  ExcludeReason reason = ExcludeReason::Adjacent;
  double sample_fraction = 0.0;  ///< fraction of samples in contact (sampled pairs only; 0 otherwise)
  std::string text;              ///< "adjacent", "zero pose", "colliding in 97.3 % of 2000 samples"
};

struct AcmReport {
  std::string model;
  AcmOptions options;
  std::vector<AcmEntry> excluded;                          ///< sorted by body order
  std::vector<std::pair<std::string, std::string>> checked;  ///< every other pair with collision geoms
  std::vector<double> checked_fraction;  ///< per checked pair: fraction of samples in contact
};

/// Computes the list for a description (its own excludes are ignored). Contact = penetration
/// (distance < 0) found by MuJoCo's own narrow-phase functions (mjCOLLISIONFUNC, margin 0,
/// contype/conaffinity respected) between the bodies' collision geoms. Only pairs that are
/// neither adjacent nor touching in the zero pose are sampled.
AcmReport computeAllowedCollisions(const ModelDescription& description, const AcmOptions& options = {});

/// The description with exactly the report's exclusions (each reason as its text).
ModelDescription applyAllowedCollisions(const ModelDescription& description, const AcmReport& report);

/// computeAllowedCollisions + applyAllowedCollisions, memoised per process on the model's MJCF
/// text and the options (the builders call this, so building a model twice costs one sampling
/// run). Thread-safe. `report` receives the report when given.
ModelDescription withAllowedCollisions(const ModelDescription& description, const AcmOptions& options = {},
                                       AcmReport* report = nullptr);

/// Human-readable report (one line per pair: "exclude A B: reason") and JSON.
std::string formatAcmReportText(const AcmReport& report);
std::string formatAcmReportJson(const AcmReport& report);

}  // namespace mmmsim::models
