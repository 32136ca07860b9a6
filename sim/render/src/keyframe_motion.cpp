// Resampling and placement (see keyframe_motion.hpp).
#include "mmmsim/render/keyframe_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "mmmsim/core/rotation.hpp"

namespace mmmsim::render {
namespace {

/// The angle equal to `a` modulo 2π nearest to `reference`.
double nearestAngle(double a, double reference) {
  return a + 2.0 * std::numbers::pi * std::round((reference - a) / (2.0 * std::numbers::pi));
}

}  // namespace

Motion resampleLinear(const Motion& motion, double rate_hz, int frames) {
  if (motion.frameCount() == 0) throw std::invalid_argument("empty motion");
  if (!(rate_hz > 0)) throw std::invalid_argument("frame rate must be positive");
  const double step_ms = 1000.0 / rate_hz;
  const double t0 = motion.timestamps_ms.front();
  if (frames <= 0) frames = static_cast<int>(std::floor(motion.durationMs() / step_ms + 1e-9)) + 1;
  Motion out(motion.layout, frames);
  size_t k = 0;
  const size_t last = static_cast<size_t>(motion.frameCount() - 1);
  for (int i = 0; i < frames; ++i) {
    const double t = t0 + i * step_ms;
    out.timestamps_ms[static_cast<size_t>(i)] = t;
    while (k < last && motion.timestamps_ms[k + 1] <= t) ++k;
    if (k == last) {
      out.frames.row(i) = motion.frames.row(static_cast<Eigen::Index>(last));
      continue;
    }
    const double ta = motion.timestamps_ms[k], tb = motion.timestamps_ms[k + 1];
    const double w = (t - ta) / (tb - ta);
    const auto ka = static_cast<Eigen::Index>(k);
    out.frames.row(i) = (1 - w) * motion.frames.row(ka) + w * motion.frames.row(ka + 1);
  }
  return out;
}

Motion placeMmmMotion(const Motion& subject_motion, double x_m, double y_m, double yaw_rad) {
  const JointSpec& tRT = subject_motion.layout->at("tRT");
  const JointSpec& RT = subject_motion.layout->at("RT");
  const Eigen::Matrix3d R_world_subject = Rz(yaw_rad);
  const Eigen::Vector3d t_world_subject_mm(1000.0 * x_m, 1000.0 * y_m, 0.0);
  Motion placed = subject_motion;
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  for (int i = 0; i < placed.frameCount(); ++i) {
    auto row = placed.frames.row(i);
    const Eigen::Vector3d p_mm(row[tRT.offset], row[tRT.offset + 1], row[tRT.offset + 2]);
    const Eigen::Vector3d p_world_mm = R_world_subject * p_mm + t_world_subject_mm;
    for (int c = 0; c < 3; ++c) row[tRT.offset + c] = p_world_mm[c];
    const Eigen::Vector3d angles(row[RT.offset], row[RT.offset + 1], row[RT.offset + 2]);
    const Eigen::Matrix3d R_world_root = R_world_subject * composeEuler(kXZY, angles);
    const EulerSolutions solutions = decomposeEuler(kXZY, R_world_root);
    // Reference: the previous frame, or for the first frame the input angles plus the yaw.
    const Eigen::Vector3d reference = i ? previous : Eigen::Vector3d(angles.x(), angles.y() + yaw_rad, angles.z());
    Eigen::Vector3d best = reference;
    double best_distance = INFINITY;
    for (const Eigen::Vector3d& s : solutions.solution) {
      Eigen::Vector3d c;
      for (int k = 0; k < 3; ++k) c[k] = nearestAngle(s[k], reference[k]);
      const double d = (c - reference).squaredNorm();
      if (d < best_distance) best_distance = d, best = c;
    }
    for (int c = 0; c < 3; ++c) row[RT.offset + c] = best[c];
    previous = best;
  }
  return placed;
}

}  // namespace mmmsim::render
