#pragma once
// Motions for stereo scenarios: keyframes in a joint layout joined by minimum-jerk segments
// (each segment starts and ends at rest: s(τ) = 10τ³ − 15τ⁴ + 6τ⁵), resampling of a motion at
// a frame rate, and placing an MMM motion in the world.
#include <Eigen/Core>
#include <vector>

#include "mmmsim/core/motion.hpp"

namespace mmmsim::render {

struct Keyframe {
  double t_ms = 0;
  Eigen::VectorXd q;  ///< one full layout vector (mm, rad)
};

/// Samples the piecewise minimum-jerk motion through the keyframes (strictly increasing t_ms)
/// every 1000 / rate_hz ms from the first keyframe to the last; the last sample is at or before
/// the last keyframe. Throws std::invalid_argument on an empty list, a size mismatch or
/// non-increasing times.
Motion sampleMinimumJerk(const LayoutPtr& layout, const std::vector<Keyframe>& keyframes, double rate_hz);

/// `frames` samples (0 = as many as fit in the motion) every 1000 / rate_hz ms from the first
/// timestamp, linearly interpolated and held at the last frame beyond the end.
Motion resampleLinear(const Motion& motion, double rate_hz, int frames);

/// An MMM motion given in the subject's own frame, moved to the world: p_world = Rz(yaw)·p + (x, y, 0)
/// for the root position (mm) and R_world_root = Rz(yaw)·R_root for the root orientation (X'Z'Y'
/// angles re-decomposed on the branch nearest the previous frame, so the angles stay continuous).
Motion placeMmmMotion(const Motion& subject_motion, double x_m, double y_m, double yaw_rad);

}  // namespace mmmsim::render
