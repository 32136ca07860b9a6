#pragma once
// The recognizer's converter module: MMM (52) → feature trajectories (the seed's Fig. 5, a
// recognizer behind its own converter; adaptation cases 1, 3 and 5).
//
// A feature frame is the position of a few body points — elbows, hands, neck, head top, knees,
// feet, chosen by group — relative to the root (hip centre) and expressed in the body's heading
// frame (the effective torso rotation R_root·R_P·R_VT6 with its tilt removed: only the twist about
// world z is taken out, so a bow still moves the points forwards). Case 3: the joints that move
// none of the selected points are ignored; case 5: every joint on a point's chain (root, pelvis,
// vt6, sternoclavicular, shoulder, elbow …) is merged into that one position.
//
// Units: body heights. The points come from the MMM's own forward kinematics (models/, segment
// lengths as fractions of H) built at H = 1, so the same joint angles give the same features for
// any subject height; the root translation (mm) is not used at all. A feature sequence is
// resampled to a fixed rate (linear interpolation of the MMM frames, then kinematics).
//
// Mirrored features swap left and right points and negate x (the subject's right): the features
// of mirrorMmm(m) (mmm_mirror.hpp) are the mirrored features of m.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mmmsim/core/motion.hpp"

namespace mmmsim::recognition {

/// A body point a feature can use. Names: "l_elbow", "l_hand", "r_elbow", "r_hand", "neck",
/// "head", "l_knee", "l_foot", "r_knee", "r_foot".
struct FeaturePointSpec {
  std::string name;
  std::string group;   ///< "arms", "trunk", "head" or "legs"
  std::string mirror;  ///< the point on the other side (itself on the midline)
  double default_weight = 1;
};
/// Every point, in feature order.
const std::vector<FeaturePointSpec>& featurePoints();
/// The groups: "arms" (elbows, hands), "trunk" (neck = the vc7 joint), "head" (head top),
/// "legs" (knees, feet).
std::vector<std::string> featureGroups();

struct FeatureOptions {
  std::vector<std::string> groups{"arms", "trunk", "head"};
  std::map<std::string, double> weights;  ///< per point name; missing = the point's default weight
  double rate_hz = 20;                    ///< resampling rate of the feature sequence
  bool mirror = false;                    ///< swap left and right (see above)
};

/// A feature trajectory: frames × (3 · points), point-major (x, y, z of point 0, then point 1, …).
struct FeatureSequence {
  std::vector<std::string> points;  ///< point names, in column order
  std::vector<double> weights;      ///< one per point
  double rate_hz = 0;
  double t0_ms = 0;                 ///< time of the first feature frame
  FrameMatrix values;               ///< body heights, root-relative, heading frame

  int frameCount() const { return static_cast<int>(values.rows()); }
  int dim() const { return static_cast<int>(values.cols()); }
  double durationS() const { return frameCount() > 1 ? (frameCount() - 1) / rate_hz : 0.0; }
};

/// The converter. Construction resolves the options (throws UsageError for an unknown group or
/// point name, a negative weight, no point selected or a rate ≤ 0). Not thread-safe (per-call
/// scratch poses): one converter per thread.
class MmmToFeatures {
 public:
  explicit MmmToFeatures(const FeatureOptions& options = {});
  ~MmmToFeatures();
  MmmToFeatures(MmmToFeatures&&) noexcept;
  MmmToFeatures& operator=(MmmToFeatures&&) noexcept;

  const FeatureOptions& options() const;
  const std::vector<std::string>& points() const;
  const std::vector<double>& weights() const;
  int dim() const;

  /// One MMM frame (52 values, mm / rad) → dim() features (body heights). No heap allocation.
  void frame(const double* mmm, double* features) const;
  /// A motion in mmmLayout(), resampled at options().rate_hz from its first to its last frame.
  /// Throws InputError for another layout or fewer than 2 frames.
  FeatureSequence operator()(const Motion& mmm) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Shorthand: MmmToFeatures(options)(mmm).
FeatureSequence mmmToFeatures(const Motion& mmm, const FeatureOptions& options = {});

/// Left and right swapped, x negated. The point list must be closed under mirroring (it is for
/// every group selection); throws std::invalid_argument otherwise.
FeatureSequence mirrored(const FeatureSequence& features);

/// Linear resampling of a feature sequence to exactly `frames` frames over the same span
/// (uniform time scaling). `frames` ≥ 2; a 1-frame input is repeated.
FrameMatrix resampleFrames(const FrameMatrix& values, int frames);

}  // namespace mmmsim::recognition
