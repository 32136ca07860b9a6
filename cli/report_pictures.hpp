#pragma once
// Pictures for the HTML reports, rendered here (the CLI) so that the checker itself needs no
// OpenGL: the checker's worst frame, and adapt's largest deviation (f2 and adapted side by side).
// When rendering fails (no display, no EGL) the report says why; the verdict never depends on it.
#include "mmmsim/validate/worst_frame.hpp"

namespace mmmsim::cli {

/// The worst frame of a check: front and three-quarter view, offending geoms in red.
validate::WorstFramePicture worstFramePicture(const validate::CheckResult& result, const validate::CheckInput& input);

/// Two poses of the same model side by side (front view each), e.g. f2's and the adapted frame.
validate::WorstFramePicture twoPosePicture(const mjModel& model, const Eigen::VectorXd& qpos_left, const Eigen::VectorXd& qpos_right,
                                           const Eigen::Vector3d& lookat_m, const std::string& caption);

}  // namespace mmmsim::cli
