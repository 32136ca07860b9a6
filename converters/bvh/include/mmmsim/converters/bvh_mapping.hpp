#pragma once
// Skeleton-mapping files: which BVH joint drives which MMM joint (JSON, converters/bvh/mappings/).
//
//   {
//     "name": "cmu", "description": "…",
//     "units": "auto" | "mm" | "cm" | "m" | "inch" | "cmu" | "unknown",
//     "up": "+y", "forward": "+z",          // the subject's up and forward axes in the BVH rest pose
//     "joints": [
//       {"mmm": "RT", "bvh": "Hips"},
//       {"mmm": "LS", "bvh": "LeftShoulder", "end": "LeftElbow"},            // align "bone"
//       {"mmm": "SB", "bvh": "Head", "end": "Head/End Site"},
//       {"mmm": "LA", "bvh": "LeftAnkle", "align": "none"}, …
//     ],
//     "compare": [{"name": "left wrist", "bvh": "LeftWrist", "mmm": "score_LW"}, …]
//   }
//
// A "bvh" or "end" may be a list of alternatives, ["Spine2", "Spine1"]: the first one the file
// has is taken (one mapping then covers the variants of a naming). "prefix" is put in front of
// every BVH name ("mixamorig:"); "extends": "<built-in name>" starts from that mapping, and the
// file's own keys replace the base's (mixamo.json is hips.json with a prefix).
//
// "bvh" is the joint whose frame gives the MMM segment's orientation. "end" is a BVH point
// ("Joint" or "Joint/End Site") at the far end of that segment: with "align": "bone" (the default
// when "end" is given) the rest pose is aligned by turning the MMM segment onto the BVH bone, and
// in every frame the segment is swung onto the current BVH bone direction (this folds in BVH
// joints between "bvh" and "end" that the MMM lacks). "align": "none" takes the BVH rest frame
// as the MMM zero pose. MMM joints not listed stay 0. "compare" names point pairs (BVH joint or
// End Site, MMM site) for the forward-kinematics agreement check.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mmmsim/converters/bvh.hpp"

namespace mmmsim::converters {

enum class BvhAlign { Bone, None };

/// A BVH point named in a mapping: alternatives, the first one a file has is used.
using BvhNames = std::vector<std::string>;

struct BvhJointMap {
  std::string mmm;  ///< MMM joint (layout name: "RT", "P", "VT6", "LS", …)
  BvhNames bvh;     ///< BVH joint whose frame gives the segment's orientation
  BvhNames end;     ///< "Joint" or "Joint/End Site"; empty = none
  BvhAlign align = BvhAlign::None;
};

struct BvhPointPair {
  std::string name;      ///< e.g. "left wrist"
  BvhNames bvh;          ///< "Joint" or "Joint/End Site"
  std::string mmm_site;  ///< a site of models::buildMmm, e.g. "score_LW"
};

struct BvhSkeletonMapping {
  std::string name, description;
  std::string source;  ///< file it came from (for messages), or "builtin:<name>"
  BvhUnit unit = BvhUnit::Auto;
  Axis up_axis = Axis::Y;
  /// R_mmm_bvh: x_mmm = R · x_bvh turns the file's axes into the MMM's (x right, y forward, z up).
  Eigen::Matrix3d R_mmm_bvh = Eigen::Matrix3d::Identity();
  std::vector<BvhJointMap> joints;
  std::vector<BvhPointPair> compare;
};

/// Parses a mapping; throws InputError("source:line:col: …") on bad JSON, an unknown MMM joint,
/// a joint listed twice, an unknown key or value, up/forward that are not two different axes.
BvhSkeletonMapping parseBvhMapping(std::string_view json, const std::string& source);
BvhSkeletonMapping readBvhMapping(const std::filesystem::path& path);

/// The mappings shipped in converters/bvh/mappings/ (embedded at build time): "mmm" (files
/// written by writeMmmAsBvh), "cmu" (CMU database, cgspeed's BVH with lowerback/Chest names),
/// "threejs" (the three.js / Daz-style skeleton of pirouette.bvh), "mixamo" (mixamorig:Hips …)
/// and "hips" (the common Hips/Spine/LeftUpLeg/LeftArm/LeftForeArm naming: LAFAN1, Truebones,
/// CMU's MotionBuilder-friendly BVH, many exporters).
std::vector<std::string> builtinBvhMappingNames();
/// The same names as one list for messages and help: "mmm, cmu, threejs, mixamo, hips".
std::string builtinBvhMappingList();
/// Throws UsageError for an unknown name.
BvhSkeletonMapping builtinBvhMapping(const std::string& name);
/// A built-in name, or otherwise a path to a mapping file.
BvhSkeletonMapping bvhMappingByNameOrPath(const std::string& name_or_path);
/// The first built-in mapping whose BVH points all exist in `skeleton` (trying mmm, cmu, threejs,
/// mixamo, hips); throws InputError naming `source`, the nearest mapping and the joints it
/// misses when none fits.
BvhSkeletonMapping detectBvhMapping(const BvhSkeleton& skeleton, const std::string& source);
/// The mapping's BVH points that `skeleton` lacks ("A" or "A|B" for alternatives), each once, in mapping order.
std::vector<std::string> missingBvhPoints(const BvhSkeletonMapping& mapping, const BvhSkeleton& skeleton);

/// Resolves the first of the alternatives ("Joint" / "Joint/End Site") the skeleton has: joint
/// index and End Site index (bvhEndSiteIndex numbering) or −1. Throws InputError naming both files
/// when it has none of them.
struct BvhPointRef {
  int joint = -1;
  int end_site = -1;  ///< −1: the joint itself
};
BvhPointRef resolveBvhPoint(const BvhSkeleton& skeleton, const BvhNames& point, const std::string& mapping_source,
                            const std::string& bvh_source);

}  // namespace mmmsim::converters
