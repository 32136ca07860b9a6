#pragma once
// BVH → MMM (SPEC §5): per frame, the BVH's own forward kinematics, then for every mapped MMM
// joint (parents first) the segment orientation the BVH asks for, re-decomposed in X'Z'Y'
// relative to the MMM parent as the MMM actually reached it; what the joint's DoF cannot take is
// reported as residual.
//
// Frames and scale. x_mmm = R_mmm_bvh · x_bvh (the mapping's up/forward axes); BVH lengths are
// multiplied by mm_per_unit. Rest-pose alignment per segment (mapping "align"): "bone" turns the
// MMM segment, carried by its parent's alignment, onto the BVH rest bone (minimal rotation), so
// e.g. a T-pose rest becomes shoulders abducted by 90°; "none" takes the BVH rest frame as the MMM
// zero pose. The root's alignment also squares the MMM hip axis with the BVH hip joints. The MMM
// root (hip centre) is placed at the midpoint of the BVH joints mapped to LH and RH.
// Reduced joints keep the segment's direction first: knee α, elbow α then forearm twist β,
// wrist α and γ from the hand's direction. Equivalent angle triples are chosen nearest to the
// previous frame (continuity), the first frame nearest to the zero pose.
#include <optional>
#include <string>
#include <vector>

#include "mmmsim/converters/bvh.hpp"
#include "mmmsim/converters/bvh_mapping.hpp"
#include "mmmsim/core/motion.hpp"

namespace mmmsim::converters {

struct BvhToMmmOptions {
  /// MMM body height [m]. Default: the BVH rest height when its unit is known, else 1.75 m.
  std::optional<double> height_m;
  /// Overrides the mapping's "units".
  std::optional<BvhUnit> unit;
};

struct BvhToMmmResult {
  Motion motion;                ///< mmmLayout(): mm, rad, ms (frame f at f · frame time)
  double height_m = 0;          ///< MMM height used
  double mm_per_unit = 0;       ///< scale applied to BVH lengths
  BvhUnit unit = BvhUnit::Auto; ///< unit after the automatic choice (Unknown: scaled to height_m)
  double bvh_height_units = 0;  ///< BVH rest-pose extent along its up axis, file units
  /// frames × mmmLayout()->joints().size(): angle between the segment orientation the BVH asks
  /// for and the one the MMM reached [rad] — what the MMM's DoF could not take, including twist
  /// moved to a neighbouring joint (0 for tRT and unmapped joints).
  FrameMatrix residual_rad;
  std::vector<std::string> unmapped_bvh_joints;  ///< BVH joints no MMM joint takes its frame from
  std::vector<std::string> warnings;
};

/// Throws InputError (naming the mapping and the BVH source) when the mapping names joints the
/// skeleton lacks, and when the motion has no frames.
BvhToMmmResult bvhToMmm(const BvhMotion& bvh, const BvhSkeletonMapping& mapping, const BvhToMmmOptions& options = {},
                        const std::string& bvh_source = "BVH");

/// Forward-kinematics agreement of a conversion: for each "compare" pair of the mapping, the
/// distance between the BVH point (its own FK, in MMM axes, scaled by mm_per_unit) and the MMM
/// site (models::forwardKinematics of buildMmm(height_m)) over all frames.
struct BvhMmmAgreement {
  std::vector<std::string> names;
  std::vector<double> rms_mm, max_mm;
  double rms_mm_all = 0, max_mm_all = 0;
};
BvhMmmAgreement compareBvhWithMmm(const BvhMotion& bvh, const BvhSkeletonMapping& mapping, const BvhToMmmResult& result,
                                  const std::string& bvh_source = "BVH");

}  // namespace mmmsim::converters
