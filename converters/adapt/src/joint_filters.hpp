#pragma once
// The channels of the capture filter: how each joint of a layout becomes whole columns to filter,
// and how the filtered columns become joint values again (capture_filter.hpp states the rules:
// translations as they are, 1-/2-DoF angles unwrapped, 3-DoF rotations as sign-continuous
// quaternions). Private to mmmsim_adapt.
//
// Three stages: load() converts the motion into channels, filter() runs the zero-phase filter on
// every channel column, store() converts back into the output. load() and store() walk the frames
// in chunks of kChunkFrames and do every joint of a chunk together, so each frame row is read
// while it is in cache and the trigonometry runs in batches; the channels are one column-major
// matrix (frames × channels: 65 for the MMM).
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "butterworth.hpp"
#include "mmmsim/converters/adapt/euler_quaternion.hpp"
#include "mmmsim/core/motion.hpp"

namespace mmmsim::adapt::detail {

inline constexpr double kChangedThreshold = 1e-9;    ///< rad or mm: a frame counts as changed above this
inline constexpr double kUnchangedRotation = 1e-12;  ///< rad: below this the original Euler angles are kept
inline constexpr int kChunkFrames = 256;

class ChannelSet {
 public:
  ChannelSet(const JointLayout& layout, int frames);

  int channelCount() const { return static_cast<int>(columns_.cols()); }
  /// Stage 1: the joints of `in` as channels.
  void load(const Motion& in);
  /// Stage 2: the zero-phase filter on every channel.
  void filter(const SosFilter& filter);
  /// Stage 3: the channels into `out`, which must hold a copy of `in`. Returns each joint's largest
  /// change [rad; mm for translations] in layout order; `changed` (one per frame) is set where some
  /// joint changed by more than kChangedThreshold.
  std::vector<double> store(const Motion& in, Motion& out, std::vector<std::uint8_t>& changed);

 private:
  enum class Kind { Translation, Angles, Quaternion };
  struct Joint {
    const JointSpec* spec;
    Kind kind;
    int first_channel;
  };
  void loadChunk(const Motion& in, int f0, int len);
  /// The joint's rotation over frames [f0, f0 + len) of m as quaternions in q (free angles from m,
  /// zeros for the fixed ones; the angle triple is left in triple_).
  void quaternionsOf(const Joint& joint, const Motion& m, int f0, int len, QuaternionColumns& q);
  /// change_[i] = angle of a[i]ᵀ·b[i] [rad].
  void quaternionChanges(const QuaternionColumns& a, const QuaternionColumns& b);
  void storeBall(const Joint& joint, const Motion& in, Motion& out, int f0, int len);

  int frames_;
  std::vector<Joint> joints_;
  Eigen::MatrixXd columns_;         ///< frames × channels, column-major: one channel per column
  std::vector<double> carry_;       ///< per channel: the previous frame's value (unwrapping, sign continuity)
  std::vector<double> turns_;       ///< per angle channel: 2π turns added so far (unwrapping)
  std::vector<double> filter_scratch_;
  // Chunk buffers (kChunkFrames each).
  std::array<std::vector<double>, 3> triple_, result_;
  QuaternionColumns q_a_, q_b_;
  std::vector<double> dist_y_, dist_x_, change_, conversion_scratch_;
};

}  // namespace mmmsim::adapt::detail
