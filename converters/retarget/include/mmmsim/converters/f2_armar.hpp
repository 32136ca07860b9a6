#pragma once
// f2: MMM (52) → ARMAR-III (27, armar3Layout()), whole body, and its inverse ARMAR-III → MMM.
//
// Per frame (SPEC §5; correspondence in armar_correspondence.hpp and README.md):
// - platform x, y, yaw from the root's ground-plane motion: yaw = the root's heading (twist of
//   R_root about world z), x/y such that the hip centre stands over the root (case 3: the root
//   height and the legs are ignored);
// - hip (Pitch, Roll, Yaw) ← Rz(yaw)ᵀ·R_root·R_P·R_VT6: the root's tilt, pelvis and vt6 merged
//   (case 5), so the torso orientation is reproduced exactly;
// - shoulders (1, 2, Upperarm) ← R_SC·R_S merged (the seed's case 5), three-axis solver;
// - elbow and forearm roll ← LE α, β; wrist 1, 2 ← LW α, γ (exact affine maps of the angles);
// - neck: Head_Tilt ← SB α (the redundancy rule), Neck 1–3 ← R_VC7·R_SB·Rx(α_SB)ᵀ, so the head
//   orientation is exact;
// - eyes (Cameras, Eye_Left, Eye_Right) = 0 (case 2).
// Two solutions of a three-axis group: within limits first, then the one nearer the previous
// frame (or zero). No solution within limits: the least-violating one, the joints flagged. This
// converter never clamps; clampToRanges() does, explicitly, and reports each clamp.
// Performance: no heap allocation per frame (fixed-size Eigen).
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "mmmsim/converters/armar_correspondence.hpp"
#include "mmmsim/core/motion.hpp"

namespace mmmsim::converters {

inline constexpr int kArmarDof = 27;

/// The groups of f2, as bit positions in F2Flags masks.
enum F2Group : int { kGroupHip = 0, kGroupNeck, kGroupShoulderL, kGroupShoulderR, kGroupCount };

/// What happened in one frame.
struct F2Flags {
  uint32_t out_of_limits = 0;  ///< bit i: ARMAR joint i (armar3Layout()) outside its range as converted
  uint32_t clamped = 0;        ///< bit i: joint i was clamped by clampToRanges()
  uint8_t ambiguous = 0;       ///< bit g: group g had a second solution within limits (chosen by continuity)
  uint8_t singular = 0;        ///< bit g: group g was at its singularity (first and last axes aligned)
  bool heading_undefined = false;  ///< root turned upside down by a half turn: yaw kept from the previous frame
  double max_violation_rad = 0;    ///< largest single-joint distance outside its range (0 when none)
  /// A frame is marked when it is outside the robot's limits or its heading is undefined.
  bool marked() const { return out_of_limits != 0 || heading_undefined; }
};

class MmmToArmar {
 public:
  explicit MmmToArmar(const models::ModelDescription& armar3);
  explicit MmmToArmar(std::shared_ptr<const ArmarCorrespondence> correspondence);

  /// One frame: `mmm` (52, mmmLayout(): mm, rad) → `armar` (27, armar3Layout(): mm, rad).
  /// `previous` is the previous output frame (continuity) or nullptr. Allocation-free.
  void convert(const double* mmm, double* armar, F2Flags& flags, const double* previous) const;
  /// Called by convert(motion, visit) once per frame with the frame index, the converted row
  /// (27, armar3Layout(): mm, rad) and its flags; it may change the row (e.g. clampToRanges()):
  /// the next frame's continuity still follows the row as f2 converted it.
  using FrameVisitor = std::function<void(int frame, double* armar, F2Flags& flags)>;

  /// A whole motion, the one loop over frames: each frame is converted with the previous
  /// frame's unchanged conversion as continuity reference, then handed to `visit` (if given).
  /// Throws std::invalid_argument when `mmm` is not in mmmLayout().
  Motion convert(const Motion& mmm, const FrameVisitor& visit) const;
  /// A whole motion; `flags` (if given) receives one entry per frame.
  Motion convert(const Motion& mmm, std::vector<F2Flags>* flags = nullptr) const;

  const ArmarCorrespondence& correspondence() const { return *c_; }

 private:
  std::shared_ptr<const ArmarCorrespondence> c_;
};

/// One clamp made by clampToRanges().
struct Clamp {
  int joint = -1;           ///< index in armar3Layout()
  double value = 0, limit = 0;  ///< before clamping, and the bound it was set to [rad]
};

/// Clamps every joint of `armar` into its range, sets `flags.clamped`, and appends one Clamp per
/// clamped joint to `clamps` (if given). Returns the number clamped. The only place f2 clamps.
int clampToRanges(const ArmarCorrespondence& c, double* armar, F2Flags& flags, std::vector<Clamp>* clamps = nullptr);

/// The inverse: ARMAR-III (27) → MMM (52), e.g. to show a robot trajectory on the human model.
/// root = platform pose (heading as RT z angle, position = hip centre, height = the MMM's standing
/// root height), P = VT6 = half of the hip rotation each, SC = 0, S = the shoulder rotation,
/// elbows/wrists by the affine maps, VC7 = the lower neck, SB = (Head_Tilt, 0, 0); legs and
/// eyes 0. Each X'Z'Y' decomposition picks its solution within the MMM limits, then by continuity.
class ArmarToMmm {
 public:
  /// `mmm` gives the MMM limits and the standing root height (buildMmm(params)).
  ArmarToMmm(const models::ModelDescription& armar3, const models::ModelDescription& mmm);
  ArmarToMmm(std::shared_ptr<const ArmarCorrespondence> correspondence, const models::ModelDescription& mmm);

  void convert(const double* armar, double* mmm, const double* previous_mmm) const;
  Motion convert(const Motion& armar) const;

  const ArmarCorrespondence& correspondence() const { return *c_; }
  double rootHeight_mm() const { return root_height_mm_; }

 private:
  std::shared_ptr<const ArmarCorrespondence> c_;
  std::vector<AngleRange> mmm_ranges_;
  double root_height_mm_ = 0;
};

}  // namespace mmmsim::converters
