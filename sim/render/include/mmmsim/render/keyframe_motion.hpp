#pragma once
// Motions for stereo scenarios: resampling of a motion at a frame rate and placing an MMM motion
// in the world. (Keyframes joined by minimum-jerk segments: core's synthesizeMinJerk,
// mmmsim/core/min_jerk.hpp, sampled with LastSample::OnGrid.)
#include <Eigen/Core>
#include <vector>

#include "mmmsim/core/motion.hpp"

namespace mmmsim::render {

/// `frames` samples (0 = as many as fit in the motion) every 1000 / rate_hz ms from the first
/// timestamp, linearly interpolated and held at the last frame beyond the end.
Motion resampleLinear(const Motion& motion, double rate_hz, int frames);

/// An MMM motion given in the subject's own frame, moved to the world: p_world = Rz(yaw)·p + (x, y, 0)
/// for the root position (mm) and R_world_root = Rz(yaw)·R_root for the root orientation (X'Z'Y'
/// angles re-decomposed on the branch nearest the previous frame, so the angles stay continuous).
Motion placeMmmMotion(const Motion& subject_motion, double x_m, double y_m, double yaw_rad);

}  // namespace mmmsim::render
