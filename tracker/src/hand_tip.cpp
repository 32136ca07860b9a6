#include "mmmsim/tracker/hand_tip.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mmmsim::tracker {

ForearmEndsPx forearmEndsPx(const Blob& b, const cv::Mat& labels, const Eigen::Vector2d& elbow, const HandTipOptions& o) {
  CV_Assert(labels.type() == CV_32S);
  ForearmEndsPx out;
  if (b.length_px < o.min_length_px || b.length_px < o.min_elongation * std::max(1.0, b.width_px)) return out;
  const Eigen::Vector2d& axis = b.axis_px;
  double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
  for (int y = b.box.y; y < b.box.y + b.box.height; ++y) {
    const int* lab = labels.ptr<int>(y);
    for (int x = std::max(b.box.x, b.view_x_lo); x < std::min(b.box.x + b.box.width, b.view_x_hi + 1); ++x) {
      if (lab[x] != b.label) continue;
      const double t = (Eigen::Vector2d(x, y) - b.centroid_px).dot(axis);
      t_min = std::min(t_min, t);
      t_max = std::max(t_max, t);
    }
  }
  const double extent = t_max - t_min;
  if (!(extent > 0)) return out;
  const Eigen::Vector2d end_min = b.centroid_px + t_min * axis, end_max = b.centroid_px + t_max * axis;
  const double d_min = (end_min - elbow).norm(), d_max = (end_max - elbow).norm();
  if (std::abs(d_max - d_min) < o.min_end_contrast * extent) return out;
  // Signed coordinate s from the distal end (s = 0) towards the proximal one (s = extent).
  const bool distal_is_max = d_max > d_min;
  const double distal_cut = o.cap_fraction * extent, proximal_cut = extent - std::min(b.width_px, 0.5 * extent);
  Eigen::Vector2d sum_d = Eigen::Vector2d::Zero(), sum_p = Eigen::Vector2d::Zero();
  int n_d = 0, n_p = 0;
  bool border_d = false, border_p = false;
  // The image border, or the edge of the part both cameras see (common_view.hpp).
  const int x_lo = std::max(0, b.view_x_lo) + o.border_px, x_hi = std::min(labels.cols - 1, b.view_x_hi) - o.border_px;
  const int y_hi = labels.rows - 1 - o.border_px;
  for (int y = b.box.y; y < b.box.y + b.box.height; ++y) {
    const int* lab = labels.ptr<int>(y);
    for (int x = std::max(b.box.x, b.view_x_lo); x < std::min(b.box.x + b.box.width, b.view_x_hi + 1); ++x) {
      if (lab[x] != b.label) continue;
      const double t = (Eigen::Vector2d(x, y) - b.centroid_px).dot(axis);
      const double s = distal_is_max ? t_max - t : t - t_min;
      const bool at_border = x < x_lo || y < o.border_px || x > x_hi || y > y_hi;
      if (s <= distal_cut) {
        sum_d += Eigen::Vector2d(x, y);
        ++n_d;
        border_d = border_d || at_border;
      }
      if (s >= proximal_cut) {
        sum_p += Eigen::Vector2d(x, y);
        ++n_p;
        border_p = border_p || at_border;
      }
    }
  }
  out.proximal = n_p > 0 && !border_p;
  out.distal = n_d > 0 && !border_d && out.proximal;  // its cap length needs both ends
  if (n_d > 0) out.p_distal_px = sum_d / n_d;
  if (n_p > 0) out.p_proximal_px = sum_p / n_p;
  return out;
}

ForearmEnds measureForearmEnds(const StereoRig& rig, const StereoBlob& sb, const cv::Mat& labels_left, const cv::Mat& labels_right,
                               const Eigen::Vector3d& p_world_elbow_m, const HandTipOptions& o) {
  ForearmEnds out;
  const ForearmEndsPx l = forearmEndsPx(sb.left, labels_left, rig.camera[0].project(p_world_elbow_m), o);
  const ForearmEndsPx r = forearmEndsPx(sb.right, labels_right, rig.camera[1].project(p_world_elbow_m), o);
  auto take = [&](bool ok_l, bool ok_r, const Eigen::Vector2d& pl, const Eigen::Vector2d& pr, Eigen::Vector3d& p) {
    if (!ok_l || !ok_r || epipolarDistancePx(rig, pl, pr) > o.max_epipolar_px) return false;
    p = rig.triangulate(pl, pr);
    return (p - sb.p_world_m).norm() <= o.max_from_centroid_m;
  };
  out.distal = take(l.distal, r.distal, l.p_distal_px, r.p_distal_px, out.p_world_distal_m);
  out.proximal = take(l.proximal, r.proximal, l.p_proximal_px, r.p_proximal_px, out.p_world_proximal_m);
  return out;
}

}  // namespace mmmsim::tracker
