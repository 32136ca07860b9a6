#include "mmmsim/tracker/cut_planes.hpp"

#include <algorithm>
#include <cmath>

namespace mmmsim::tracker {

namespace {

// The plane of pixel column u (vertical = false) or row v (vertical = true); `keep_below`: the
// visible side is u ≤ column (v ≤ row).
Eigen::Vector4d borderPlane(const PinholeCamera& cam, double at_px, bool row, bool keep_below) {
  // In camera coordinates the border is x − k z = 0 (y − k z = 0 for rows).
  Eigen::Vector3d n_cam = row ? Eigen::Vector3d(0, 1, -(at_px - cam.cy) / cam.fy) : Eigen::Vector3d(1, 0, -(at_px - cam.cx) / cam.fx);
  if (keep_below) n_cam = -n_cam;
  const Eigen::Vector3d n_world = cam.R_cam_world.transpose() * n_cam;
  Eigen::Vector4d plane;
  plane << n_world, n_cam.dot(cam.t_cam_world_m);
  return plane;
}

}  // namespace

int appendCutPlanes(const Blob& b, const PinholeCamera& cam, int border_px, std::array<Eigen::Vector4d, 8>& planes, int count,
                    bool* column) {
  auto add = [&](const Eigen::Vector4d& p) {
    if (count < static_cast<int>(planes.size())) planes[static_cast<size_t>(count++)] = p;
  };
  const int x0 = b.box.x, x1 = b.box.x + b.box.width - 1, y0 = b.box.y, y1 = b.box.y + b.box.height - 1;
  const int lo = std::max(0, b.view_x_lo), hi = std::min(cam.width - 1, b.view_x_hi);
  const bool cut_lo = x0 < lo + border_px, cut_hi = x1 > hi - border_px;
  if (cut_lo) add(borderPlane(cam, lo - 0.5, false, false));
  if (cut_hi) add(borderPlane(cam, hi + 0.5, false, true));
  if (column && (cut_lo || cut_hi)) *column = true;
  if (y0 < border_px) add(borderPlane(cam, -0.5, true, false));
  if (y1 > cam.height - 1 - border_px) add(borderPlane(cam, cam.height - 0.5, true, true));
  return count;
}

Eigen::Vector3d visibleSkinOffset(const HmcGeometry& g, const HmcPose& pose, Side side, const Eigen::Vector4d* planes, int count) {
  if (count <= 0) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d& elbow = pose.p_world_elbow_m[side];
  const Eigen::Vector3d dir = pose.R(forearm(side)).col(2);  // P(z) = elbow + z·dir (z ≤ 0 towards the hand)
  double lo = g.skin_lo_m, hi = g.skin_hi_m;
  const double full_mid = 0.5 * (lo + hi);
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector4d& p = planes[k];
    const double a = p.head<3>().dot(elbow) + p[3], s = p.head<3>().dot(dir);  // f(z) = a + s z ≥ 0 visible
    if (std::abs(s) < 1e-12) continue;
    const double z = -a / s;
    if (s > 0)
      lo = std::max(lo, z);
    else
      hi = std::min(hi, z);
  }
  if (lo > hi) {
    // Nothing in view: the end of the interval nearest to it.
    const double m = lo > g.skin_hi_m ? g.skin_hi_m : g.skin_lo_m;
    lo = hi = m;
  }
  return (0.5 * (lo + hi) - full_mid) * dir;
}

}  // namespace mmmsim::tracker
