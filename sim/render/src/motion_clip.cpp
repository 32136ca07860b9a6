// Windows, speed and placement of captured motion for stereo scenes (see motion_clip.hpp).
#include "mmmsim/render/motion_clip.hpp"

#include <cmath>
#include <stdexcept>

#include "mmmsim/core/rotation.hpp"
#include "mmmsim/render/keyframe_motion.hpp"

namespace mmmsim::render {

Motion clipMotion(const Motion& mmm, double start_ms, double end_ms, double speed) {
  if (!(speed > 0) || !std::isfinite(speed)) throw std::invalid_argument("speed must be positive");
  if (mmm.frameCount() == 0) throw std::invalid_argument("empty motion");
  const double t0 = mmm.timestamps_ms.front();
  std::vector<Eigen::Index> kept;
  for (int i = 0; i < mmm.frameCount(); ++i) {
    const double t = mmm.timestamps_ms[static_cast<size_t>(i)] - t0;
    if (t >= start_ms - 1e-9 && (end_ms < 0 || t <= end_ms + 1e-9)) kept.push_back(i);
  }
  if (kept.empty()) throw std::invalid_argument("the time window holds no frame of the motion");
  Motion out(mmm.layout, static_cast<int>(kept.size()));
  const double first_ms = mmm.timestamps_ms[static_cast<size_t>(kept.front())];
  for (size_t k = 0; k < kept.size(); ++k) {
    out.frames.row(static_cast<Eigen::Index>(k)) = mmm.frames.row(kept[k]);
    out.timestamps_ms[k] = (mmm.timestamps_ms[static_cast<size_t>(kept[k])] - first_ms) / speed;
  }
  return out;
}

double rootHeadingRad(double rx, double ry, double rz) {
  const Eigen::Vector3d forward = composeEuler(kXZY, Eigen::Vector3d(rx, ry, rz)) * Eigen::Vector3d::UnitY();
  // Rz(ψ)·ŷ = (−sin ψ, cos ψ, 0).
  return std::atan2(-forward.x(), forward.y());
}

double meanRootHeadingRad(const Motion& mmm) {
  const JointSpec& RT = mmm.layout->at("RT");
  double s = 0, c = 0;
  for (int i = 0; i < mmm.frameCount(); ++i) {
    const double h = rootHeadingRad(mmm.frames(i, RT.offset), mmm.frames(i, RT.offset + 1), mmm.frames(i, RT.offset + 2));
    s += std::sin(h), c += std::cos(h);
  }
  return std::atan2(s, c);
}

Motion recentreMmmMotion(const Motion& mmm, double height_scale) {
  if (mmm.frameCount() == 0) throw std::invalid_argument("empty motion");
  if (!(height_scale > 0)) throw std::invalid_argument("height scale must be positive");
  const JointSpec& tRT = mmm.layout->at("tRT");
  Motion shifted = mmm;
  const double x0_mm = mmm.frames.col(tRT.offset).mean(), y0_mm = mmm.frames.col(tRT.offset + 1).mean();
  for (int i = 0; i < shifted.frameCount(); ++i) {
    auto row = shifted.frames.row(i);
    row[tRT.offset] -= x0_mm;
    row[tRT.offset + 1] -= y0_mm;
  }
  const double heading_rad = meanRootHeadingRad(mmm);
  Motion placed = placeMmmMotion(shifted, 0, 0, -heading_rad);
  for (int i = 0; i < placed.frameCount(); ++i)
    for (int c = 0; c < 3; ++c) placed.frames(i, tRT.offset + c) *= height_scale;
  return placed;
}

}  // namespace mmmsim::render
