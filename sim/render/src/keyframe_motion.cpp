// Keyframe motions, resampling and placement (see keyframe_motion.hpp).
#include "mmmsim/render/keyframe_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "mmmsim/core/rotation.hpp"

namespace mmmsim::render {
namespace {

double minimumJerk(double tau) { return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau)); }

/// The angle equal to `a` modulo 2π nearest to `reference`.
double nearestAngle(double a, double reference) {
  return a + 2.0 * std::numbers::pi * std::round((reference - a) / (2.0 * std::numbers::pi));
}

}  // namespace

Motion sampleMinimumJerk(const LayoutPtr& layout, const std::vector<Keyframe>& keyframes, double rate_hz) {
  if (keyframes.empty()) throw std::invalid_argument("no keyframes");
  if (!(rate_hz > 0)) throw std::invalid_argument("frame rate must be positive");
  for (size_t k = 0; k < keyframes.size(); ++k) {
    if (keyframes[k].q.size() != layout->dof()) throw std::invalid_argument("keyframe size does not match the layout");
    if (k && !(keyframes[k].t_ms > keyframes[k - 1].t_ms)) throw std::invalid_argument("keyframe times must increase");
  }
  const double step_ms = 1000.0 / rate_hz;
  const double t0 = keyframes.front().t_ms, t1 = keyframes.back().t_ms;
  const int frames = static_cast<int>(std::floor((t1 - t0) / step_ms + 1e-9)) + 1;
  Motion motion(layout, frames);
  size_t segment = 0;
  for (int i = 0; i < frames; ++i) {
    const double t = t0 + i * step_ms;
    motion.timestamps_ms[static_cast<size_t>(i)] = t;
    while (segment + 2 < keyframes.size() && t > keyframes[segment + 1].t_ms) ++segment;
    if (keyframes.size() == 1) {
      motion.frames.row(i) = keyframes[0].q.transpose();
      continue;
    }
    const Keyframe& a = keyframes[segment];
    const Keyframe& b = keyframes[segment + 1];
    const double tau = std::clamp((t - a.t_ms) / (b.t_ms - a.t_ms), 0.0, 1.0);
    motion.frames.row(i) = (a.q + minimumJerk(tau) * (b.q - a.q)).transpose();
  }
  return motion;
}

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
