#pragma once
// MMM → BVH: the MMM skeleton (models::buildMmm of the given height) and its motion as a BVH file
// that animation tools (Blender's importer: forward −Z, up Y, its defaults) open as is.
//
// Axes: the usual BVH convention, y up and the subject facing +z, so BVH x is the subject's
// left: x_bvh = −x_mmm, y_bvh = z_mmm, z_bvh = y_mmm. One BVH joint per MMM body, named like the
// bodies (root, BP, BT, BLN, BUN, LSC, LS, LE, LW, RSC, …, LH, LK, LA, …); rest pose = the MMM
// zero pose. Every joint has "Xrotation Yrotation Zrotation" (the root also Xposition Yposition
// Zposition first): in these axes that is exactly the MMM's X'Z'Y' — BVH channel values
// (−α, β, γ) in degrees for MMM angles (α, β, γ); fixed angles of reduced joints are written as 0.
// End Sites: the head top, the fingertips, and the toes (0.10 H forward at sole height).
// Frame Time = the median frame step; BVH cannot hold irregular timestamps (reported).
#include <filesystem>
#include <string>
#include <vector>

#include "mmmsim/converters/bvh.hpp"
#include "mmmsim/core/body_height.hpp"
#include "mmmsim/core/motion.hpp"

namespace mmmsim::converters {

struct MmmToBvhOptions {
  double height_m = kDefaultBodyHeight_m;                ///< MMM body height of the skeleton
  BvhUnit unit = BvhUnit::Centimetre;    ///< mm, cm, m or inch
};

struct MmmBvhText {
  std::string text;
  std::vector<std::string> warnings;  ///< e.g. irregular timestamps
};

/// Throws InputError when the motion is not in the MMM layout, is empty or holds a non-finite
/// value; UsageError for an unusable unit or height.
MmmBvhText formatMmmAsBvh(const Motion& motion, const MmmToBvhOptions& options = {});
/// Writes formatMmmAsBvh atomically; returns its warnings.
std::vector<std::string> writeMmmAsBvh(const std::filesystem::path& path, const Motion& motion, const MmmToBvhOptions& options = {});

}  // namespace mmmsim::converters
