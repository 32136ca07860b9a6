#include "mmmsim/tracker/skin_blobs.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace mmmsim::tracker {

std::vector<Blob> findSkinBlobs(const cv::Mat& image, const SkinOptions& o, SkinScratch& s) {
  CV_Assert(image.type() == CV_8UC3);
  cv::cvtColor(image, s.hsv, cv::COLOR_BGR2HSV);
  s.mask.create(image.size(), CV_8UC1);
  for (int y = 0; y < image.rows; ++y) {
    const cv::Vec3b* in = s.hsv.ptr<cv::Vec3b>(y);
    std::uint8_t* out = s.mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < image.cols; ++x) {
      const int h = in[x][0], sat = in[x][1], v = in[x][2];
      const bool hue_ok = h <= o.hue_high || h >= o.hue_wrap_low;
      out[x] = (hue_ok && sat >= o.sat_low && sat <= o.sat_high && v >= o.val_low && v <= o.val_high) ? 255 : 0;
    }
  }
  if (o.open_radius_px > 0) {
    if (s.kernel.empty() || s.kernel.rows != 2 * o.open_radius_px + 1)
      s.kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * o.open_radius_px + 1, 2 * o.open_radius_px + 1));
    cv::morphologyEx(s.mask, s.mask, cv::MORPH_OPEN, s.kernel);
  }
  const int n = cv::connectedComponentsWithStats(s.mask, s.labels, s.stats, s.centroids, 8, CV_32S);
  std::vector<Blob> blobs;
  for (int i = 1; i < n; ++i) {
    const int area = s.stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < o.min_area_px) continue;
    Blob b;
    b.area_px = area;
    b.centroid_px = {s.centroids.at<double>(i, 0), s.centroids.at<double>(i, 1)};
    b.box = cv::Rect(s.stats.at<int>(i, cv::CC_STAT_LEFT), s.stats.at<int>(i, cv::CC_STAT_TOP), s.stats.at<int>(i, cv::CC_STAT_WIDTH),
                     s.stats.at<int>(i, cv::CC_STAT_HEIGHT));
    blobs.push_back(b);
  }
  std::sort(blobs.begin(), blobs.end(), [](const Blob& a, const Blob& b) {
    if (a.area_px != b.area_px) return a.area_px > b.area_px;
    return a.centroid_px.x() < b.centroid_px.x();
  });
  if (static_cast<int>(blobs.size()) > o.max_blobs) blobs.resize(o.max_blobs);
  return blobs;
}

double epipolarDistancePx(const StereoRig& rig, const Eigen::Vector2d& pl, const Eigen::Vector2d& pr) {
  // The epipolar plane through both optical centres and the left ray; distance of the right ray
  // from it, expressed in right-image pixels at the right pixel.
  const Eigen::Vector3d o0 = rig.camera[0].p_world_centre_m, o1 = rig.camera[1].p_world_centre_m;
  const Eigen::Vector3d d0 = rig.camera[0].rayWorld(pl);
  Eigen::Vector3d n = (o1 - o0).cross(d0);
  if (n.norm() < 1e-12) return 0;
  n.normalize();
  // Right ray in camera-1 coordinates, normalised to z = 1: its component along n is an angle.
  const Eigen::Vector3d d1 = rig.camera[1].rayWorld(pr);
  const double sin_angle = d1.dot(n);
  return std::abs(sin_angle) * rig.camera[1].fy;
}

std::vector<StereoBlob> matchStereoBlobs(const StereoRig& rig, const std::vector<Blob>& left, const std::vector<Blob>& right,
                                         const StereoMatchOptions& o) {
  struct Candidate {
    double cost;
    int l, r;
    double epi;
  };
  std::vector<Candidate> cands;
  for (int i = 0; i < static_cast<int>(left.size()); ++i) {
    for (int j = 0; j < static_cast<int>(right.size()); ++j) {
      const double ratio = left[i].area_px / std::max(1.0, right[j].area_px);
      if (ratio > o.max_area_ratio || ratio < 1.0 / o.max_area_ratio) continue;
      const double epi = epipolarDistancePx(rig, left[i].centroid_px, right[j].centroid_px);
      const double tol = o.max_epipolar_px + 0.25 * std::sqrt(std::min(left[i].area_px, right[j].area_px));
      if (epi > tol) continue;
      const Eigen::Vector3d p = rig.triangulate(left[i].centroid_px, right[j].centroid_px);
      const Eigen::Vector3d p_cam = rig.camera[0].R_cam_world * p + rig.camera[0].t_cam_world_m;
      if (p_cam.z() < o.min_depth_m || p_cam.z() > o.max_depth_m) continue;
      cands.push_back({epi / tol + std::abs(std::log(ratio)), i, j, epi});
    }
  }
  std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
    if (a.cost != b.cost) return a.cost < b.cost;
    return a.l != b.l ? a.l < b.l : a.r < b.r;
  });
  std::vector<bool> used_l(left.size()), used_r(right.size());
  std::vector<StereoBlob> out;
  for (const Candidate& c : cands) {
    if (used_l[c.l] || used_r[c.r]) continue;
    used_l[c.l] = used_r[c.r] = true;
    StereoBlob sb;
    sb.left = left[c.l];
    sb.right = right[c.r];
    sb.p_world_m = rig.triangulate(sb.left.centroid_px, sb.right.centroid_px);
    sb.epipolar_px = c.epi;
    const double depth = (rig.camera[0].R_cam_world * sb.p_world_m + rig.camera[0].t_cam_world_m).z();
    sb.size_m = 2.0 * std::sqrt(sb.left.area_px / std::numbers::pi) * depth / rig.camera[0].fx;
    out.push_back(sb);
  }
  // Largest first, as the blobs.
  std::sort(out.begin(), out.end(), [](const StereoBlob& a, const StereoBlob& b) { return a.left.area_px > b.left.area_px; });
  return out;
}

}  // namespace mmmsim::tracker
