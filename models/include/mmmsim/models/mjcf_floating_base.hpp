#pragma once
// A user's MJCF with its floating base as six named scalar joints: the free joint of the base body
// is replaced by slides base_x, base_y, base_z (world axes) and hinges base_yaw, base_pitch,
// base_roll (R_world_base = Rz·Ry·Rx, listed in that order so that MuJoCo composes them so), the
// base body's pose goes to the joints (pos 0, no rotation), and every keyframe's 7 free-joint
// numbers become the 6 joint values. Kinematically the same model; but now every layout, check
// and report of mmmsim works on the base as on any other joint (as on the MMM's root slides and
// ARMAR-III's platform). `<include>`s are expanded (paths relative to the main file, as MuJoCo
// does) and the mesh/texture directories made absolute, so that the text compiles from memory.
#include <filesystem>
#include <string>
#include <vector>

namespace mmmsim::models {

struct FloatingBaseRewrite {
  std::string free_joint;  ///< the free joint's name (freejoint, or joint type="free")
  int free_qpos_adr = 0;   ///< its qpos address in the original compiled model
  /// qpos of each keyframe of the original model, in document order (nq numbers each).
  std::vector<std::vector<double>> key_qpos;
};

/// The rewritten MJCF text. Throws InputError naming the file for an unreadable or malformed
/// file or include, a missing free joint, or a base body that already has other joints, or when
/// the model already has a joint named like one of the six.
std::string mjcfWithFloatingBaseJoints(const std::filesystem::path& path, const FloatingBaseRewrite& rewrite);

}  // namespace mmmsim::models
