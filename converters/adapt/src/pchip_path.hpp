#pragma once
// The path through a trajectory's samples used by the stretch re-timing: per joint, a
// shape-preserving piecewise cubic Hermite interpolant in s = frame index (Fritsch–Carlson
// tangents). C1 in s, q'' piecewise linear (it may jump at the samples). On every interval
// [k, k+1] each joint stays between q_k and q_{k+1}: a joint never leaves the range its samples
// span, flat stretches (e.g. clamped at a joint limit) stay flat.
#include "mmmsim/converters/adapt/rate_limits.hpp"

namespace mmmsim::adapt::detail {

class PchipPath {
 public:
  /// Keeps a reference to `q` (frames × joints, ≥ 2 frames): it must outlive the path.
  explicit PchipPath(const PathMatrix& q);

  int frames() const { return static_cast<int>(q_.rows()); }
  int joints() const { return static_cast<int>(q_.cols()); }

  /// q(s) for s in [0, frames − 1] into out[joints].
  void evaluate(double s, double* out) const;

  /// q'(s) and q''(s) (per frame, per frame²) at s = k + u on interval k (0 ≤ k < frames − 1,
  /// u in [0, 1]); the one-sided values of interval k at its ends.
  void derivatives(int k, double u, double* d1, double* d2) const;

 private:
  const PathMatrix& q_;
  PathMatrix m_;  ///< tangents dq/ds at the samples, frames × joints
};

}  // namespace mmmsim::adapt::detail
