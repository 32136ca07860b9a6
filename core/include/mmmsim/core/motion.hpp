#pragma once
// A motion: a joint layout, one timestamp per frame and one configuration vector per frame.
#include <Eigen/Core>
#include <vector>

#include "mmmsim/core/joint_layout.hpp"

namespace mmmsim {

/// Row-major so that one frame is one contiguous row.
using FrameMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Motion {
  LayoutPtr layout;
  std::vector<double> timestamps_ms;  ///< one per frame, strictly increasing
  FrameMatrix frames;                 ///< frames × layout->dof(); translations in mm, angles in rad

  Motion() = default;
  /// An all-zero motion of `frame_count` frames.
  Motion(LayoutPtr layout_, int frame_count);

  int frameCount() const { return static_cast<int>(frames.rows()); }
  int dof() const { return static_cast<int>(frames.cols()); }
  double durationMs() const { return timestamps_ms.empty() ? 0.0 : timestamps_ms.back() - timestamps_ms.front(); }
};

/// Sampling statistics of a motion's timestamps.
struct TimingInfo {
  double duration_ms = 0;
  double rate_hz = 0;        ///< from the median step; 0 with fewer than 2 frames
  double min_step_ms = 0, max_step_ms = 0;
  bool regular = true;       ///< every step within 1 % (or 1e-6 ms) of the median step
};
TimingInfo timingOf(const Motion& motion);

}  // namespace mmmsim
