#pragma once
// The per-joint work of the capture filter: translations as they are, 1-/2-DoF angles unwrapped,
// 3-DoF rotations as sign-continuous quaternions (capture_filter.hpp states the rules). Private
// to mmmsim_adapt.
//
// Memory: only the channels of the joint at hand are held as whole columns (≤ 4 × frames doubles);
// everything else runs in chunks of kChunkFrames, so a 60,000-frame motion needs ~3 MB besides the
// output (allocating, i.e. page-faulting, whole-motion copies cost more than the filtering).
#include <array>
#include <cstdint>
#include <vector>

#include "butterworth.hpp"
#include "mmmsim/converters/adapt/euler_quaternion.hpp"
#include "mmmsim/core/motion.hpp"

namespace mmmsim::adapt::detail {

inline constexpr double kChangedThreshold = 1e-9;    ///< rad or mm: a frame counts as changed above this
inline constexpr double kUnchangedRotation = 1e-12;  ///< rad: below this the original Euler angles are kept
inline constexpr int kChunkFrames = 512;

/// Buffers of one filterMmmMotion call, reused for every joint (nothing is allocated per frame).
struct JointFilterWorkspace {
  explicit JointFilterWorkspace(int frames);

  int n;
  std::array<std::vector<double>, 4> column;  ///< whole columns: the joint's filtered channels
  std::vector<double> filter_scratch;
  std::vector<std::uint8_t> changed;          ///< per frame: some joint moved by > kChangedThreshold
  // Chunk buffers (kChunkFrames each).
  std::array<std::vector<double>, 3> chunk_in, chunk_out;  ///< Euler triples (zeros for fixed angles)
  QuaternionColumns q_in, q_out;
  std::vector<double> dist_y, dist_x, change, conversion_scratch;
};

/// Filters one joint of `in` into `out` (which holds a copy of `in`; only this joint's components
/// are written), marks ws.changed and returns the joint's largest change over the frames [rad, or mm
/// for translations].
double filterJoint(const JointSpec& spec, const SosFilter& filter, const Motion& in, Motion& out, JointFilterWorkspace& ws);

}  // namespace mmmsim::adapt::detail
