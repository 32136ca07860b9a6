#include "mmmsim/tracker/skin_blobs.hpp"

#include <algorithm>
#include <array>
#include <limits>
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
      const bool hue_ok = (h >= o.hue_low && h <= o.hue_high) || h >= o.hue_wrap_low;
      out[x] = (hue_ok && sat >= o.sat_low && sat <= o.sat_high && v >= o.val_low && v <= o.val_high) ? 255 : 0;
    }
  }
  if (o.open_radius_px > 0) {
    if (s.kernel.empty() || s.kernel.rows != 2 * o.open_radius_px + 1)
      s.kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * o.open_radius_px + 1, 2 * o.open_radius_px + 1));
    cv::morphologyEx(s.mask, s.mask, cv::MORPH_OPEN, s.kernel);
  }
  if (o.close_radius_px > 0) {
    const int k = 2 * o.close_radius_px + 1;
    if (s.close_kernel.empty() || s.close_kernel.rows != k) s.close_kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k));
    cv::morphologyEx(s.mask, s.mask, cv::MORPH_CLOSE, s.close_kernel);
  }
  const int n = cv::connectedComponentsWithStats(s.mask, s.labels, s.stats, s.centroids, 8, CV_32S);
  std::vector<Blob> blobs;
  for (int i = 1; i < n; ++i) {
    const int area = s.stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < o.min_area_px) continue;
    Blob b;
    b.label = i;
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
  // Colour statistics and second moments of each kept blob (one pass over their boxes).
  for (Blob& b : blobs) {
    double sh = 0, ss = 0, sv = 0, shh = 0, sss = 0;
    BlobMoments m;
    for (int y = b.box.y; y < b.box.y + b.box.height; ++y) {
      const cv::Vec3b* hsv = s.hsv.ptr<cv::Vec3b>(y);
      const int* lab = s.labels.ptr<int>(y);
      for (int x = b.box.x; x < b.box.x + b.box.width; ++x) {
        if (lab[x] != b.label) continue;
        const int h = hsv[x][0];
        const double hh = h > 90 ? h - 180 : h;
        sh += hh;
        shh += hh * hh;
        ss += hsv[x][1];
        sss += static_cast<double>(hsv[x][1]) * hsv[x][1];
        sv += hsv[x][2];
        m.add(x - b.box.x, y - b.box.y);
      }
    }
    if (const int n = m.n; n > 0) {
      b.mean_hue = sh / n;
      b.mean_sat = ss / n;
      b.mean_val = sv / n;
      b.sd_hue = std::sqrt(std::max(0.0, shh / n - b.mean_hue * b.mean_hue));
      b.sd_sat = std::sqrt(std::max(0.0, sss / n - b.mean_sat * b.mean_sat));
      m.setShape(b);
    }
  }
  return blobs;
}

void BlobMoments::setShape(Blob& b) const {
  const double mx = sx / n, my = sy / n;
  const double cxx = sxx / n - mx * mx, cyy = syy / n - my * my, cxy = sxy / n - mx * my;
  const double lambda_max = 0.5 * (cxx + cyy) + std::sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
  b.length_px = std::sqrt(12.0 * std::max(0.0, lambda_max));
  b.width_px = std::sqrt(12.0 * std::max(0.0, cxx + cyy - lambda_max));
  // Eigenvector of λ_max: (cxy, λ − cxx), or (λ − cyy, cxy); the better conditioned one.
  Eigen::Vector2d axis(cxy, lambda_max - cxx);
  const Eigen::Vector2d other(lambda_max - cyy, cxy);
  if (other.squaredNorm() > axis.squaredNorm()) axis = other;
  b.axis_px = axis.norm() > 1e-12 ? Eigen::Vector2d(axis.normalized()) : Eigen::Vector2d::UnitX();
}

SkinOptions adaptedSkinOptions(const SkinOptions& g, const Blob& reference, int min_hue_tol, int min_sat_tol, double spread) {
  SkinOptions o = g;
  const double mean_hue = reference.mean_hue, mean_sat = reference.mean_sat;
  const int hue_tol = std::max(min_hue_tol, static_cast<int>(std::ceil(spread * reference.sd_hue)));
  const int sat_tol = std::max(min_sat_tol, static_cast<int>(std::ceil(spread * reference.sd_sat)));
  const int lo = static_cast<int>(std::floor(mean_hue)) - hue_tol, hi = static_cast<int>(std::ceil(mean_hue)) + hue_tol;
  o.hue_high = std::min(g.hue_high, hi);
  if (lo > 0 || g.hue_low > 0) {
    o.hue_low = std::max(g.hue_low, lo);
    o.hue_wrap_low = 181;  // no wrapped reds
  } else {
    o.hue_low = 0;
    o.hue_wrap_low = std::max(g.hue_wrap_low, 180 + lo);
  }
  o.sat_low = std::max(g.sat_low, static_cast<int>(mean_sat) - sat_tol);
  o.sat_high = std::min(g.sat_high, static_cast<int>(mean_sat) + sat_tol);
  return o;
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

std::vector<StereoBlob> matchStereoBlobs(const StereoRig& rig, const std::vector<Blob>& left_in, const std::vector<Blob>& right_in,
                                         const StereoMatchOptions& o) {
  // At most kMax blobs per image (the largest), so that every one-to-one matching can be tried.
  constexpr int kMax = 5;
  const int nl = std::min<int>(kMax, static_cast<int>(left_in.size()));
  const int nr = std::min<int>(kMax, static_cast<int>(right_in.size()));
  // Pairwise costs; infinity = not a possible pair (epipolar distance, size, depth range).
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double cost[kMax][kMax];
  double epi[kMax][kMax];
  for (int i = 0; i < nl; ++i) {
    for (int j = 0; j < nr; ++j) {
      cost[i][j] = kInf;
      const Blob& a = left_in[static_cast<size_t>(i)];
      const Blob& b = right_in[static_cast<size_t>(j)];
      const double ratio = a.area_px / std::max(1.0, b.area_px);
      if (ratio > o.max_area_ratio || ratio < 1.0 / o.max_area_ratio) continue;
      epi[i][j] = epipolarDistancePx(rig, a.centroid_px, b.centroid_px);
      const double tol = o.max_epipolar_px + 0.25 * std::sqrt(std::min(a.area_px, b.area_px));
      if (epi[i][j] > tol) continue;
      const Eigen::Vector3d p = rig.triangulate(a.centroid_px, b.centroid_px);
      const Eigen::Vector3d p_cam = rig.camera[0].R_cam_world * p + rig.camera[0].t_cam_world_m;
      if (p_cam.z() < o.min_depth_m || p_cam.z() > o.max_depth_m) continue;
      const double shape = std::abs(std::log(std::max(1, a.box.width) / static_cast<double>(std::max(1, b.box.width)))) +
                           std::abs(std::log(std::max(1, a.box.height) / static_cast<double>(std::max(1, b.box.height))));
      cost[i][j] = epi[i][j] / tol + std::abs(std::log(ratio)) + shape;
    }
  }
  // Exhaustive search: most pairs first, then the smallest summed cost; pairs whose left-right order
  // differs between the images (on overlapping rows) cost one extra unit each.
  int best_count = -1;
  double best_cost = kInf;
  std::array<int, kMax> assign{}, best{};
  assign.fill(-1);
  best.fill(-1);
  std::array<bool, kMax> used{};
  auto crossingPenalty = [&](const std::array<int, kMax>& m) {
    double pen = 0;
    for (int i = 0; i < nl; ++i)
      for (int k = i + 1; k < nl; ++k) {
        if (m[i] < 0 || m[k] < 0) continue;
        const Blob &a = left_in[static_cast<size_t>(i)], &c = left_in[static_cast<size_t>(k)];
        const bool rows_overlap = a.box.y < c.box.y + c.box.height && c.box.y < a.box.y + a.box.height;
        const double du_left = a.centroid_px.x() - c.centroid_px.x();
        const double du_right = right_in[static_cast<size_t>(m[i])].centroid_px.x() - right_in[static_cast<size_t>(m[k])].centroid_px.x();
        if (rows_overlap && du_left * du_right < 0) pen += 1.0;
      }
    return pen;
  };
  auto search = [&](auto&& self, int i, int count, double sum) -> void {
    if (i >= nl || i >= kMax) {
      const double total = sum + crossingPenalty(assign);
      if (count > best_count || (count == best_count && total < best_cost)) {
        best_count = count;
        best_cost = total;
        best = assign;
      }
      return;
    }
    assign[i] = -1;
    self(self, i + 1, count, sum);
    for (int j = 0; j < nr; ++j) {
      if (used[j] || !std::isfinite(cost[i][j])) continue;
      used[j] = true;
      assign[i] = j;
      self(self, i + 1, count + 1, sum + cost[i][j]);
      used[j] = false;
      assign[i] = -1;
    }
  };
  search(search, 0, 0, 0.0);

  std::vector<StereoBlob> out;
  for (int i = 0; i < nl; ++i) {
    if (best[i] < 0) continue;
    StereoBlob sb;
    sb.left = left_in[static_cast<size_t>(i)];
    sb.right = right_in[static_cast<size_t>(best[i])];
    sb.p_world_m = rig.triangulate(sb.left.centroid_px, sb.right.centroid_px);
    sb.epipolar_px = epi[i][best[i]];
    sb.disparity_px = sb.left.centroid_px.x() - sb.right.centroid_px.x();
    const double depth = (rig.camera[0].R_cam_world * sb.p_world_m + rig.camera[0].t_cam_world_m).z();
    sb.size_m = 2.0 * std::sqrt(sb.left.area_px / std::numbers::pi) * depth / rig.camera[0].fx;
    sb.length_m = sb.left.length_px * depth / rig.camera[0].fx;
    out.push_back(sb);
  }
  // Largest first, as the blobs.
  std::sort(out.begin(), out.end(), [](const StereoBlob& a, const StereoBlob& b) { return a.left.area_px > b.left.area_px; });
  return out;
}

}  // namespace mmmsim::tracker

namespace mmmsim::tracker {

bool isRectified(const StereoRig& rig) {
  const PinholeCamera &a = rig.camera[0], &b = rig.camera[1];
  if (std::abs(a.fx - b.fx) > 1e-6 * a.fx || std::abs(a.fy - b.fy) > 1e-6 * a.fy || std::abs(a.cx - b.cx) > 1e-6 ||
      std::abs(a.cy - b.cy) > 1e-6)
    return false;
  if ((a.R_cam_world - b.R_cam_world).norm() > 1e-9) return false;
  // The right centre on the left camera's x axis.
  const Eigen::Vector3d d_cam = a.R_cam_world * (b.p_world_centre_m - a.p_world_centre_m);
  return d_cam.x() > 0 && std::abs(d_cam.y()) < 1e-6 * d_cam.x() && std::abs(d_cam.z()) < 1e-6 * d_cam.x();
}

void refineDisparities(const StereoRig& rig, const cv::Mat& left_gray, const cv::Mat& right_gray, const cv::Mat& labels_left,
                       std::vector<StereoBlob>& blobs, const DisparityOptions& o) {
  if (!o.enabled || !isRectified(rig)) return;
  CV_Assert(left_gray.type() == CV_8UC1 && right_gray.type() == CV_8UC1 && labels_left.type() == CV_32S);
  constexpr int kMaxShifts = 2 * 8 + 1;
  const int search = std::clamp(o.search_px, 1, 8);
  const int m = std::max(0, o.margin_px);
  for (StereoBlob& sb : blobs) {
    const Blob& b = sb.left;
    if (b.area_px < o.min_area_px) continue;
    const int d0 = static_cast<int>(std::lround(sb.disparity_px));
    const int dy = static_cast<int>(std::lround(sb.right.centroid_px.y() - b.centroid_px.y()));
    const cv::Rect box = (cv::Rect(b.box.x - m, b.box.y - m, b.box.width + 2 * m, b.box.height + 2 * m)) &
                         cv::Rect(0, 0, left_gray.cols, left_gray.rows);
    const int row_step = std::max(1, static_cast<int>(b.area_px) / std::max(1, o.max_pixels) + 1);
    double ssd[kMaxShifts] = {};
    int count[kMaxShifts] = {};
    for (int y = box.y; y < box.y + box.height; y += row_step) {
      const int yr = y + dy;
      if (yr < 0 || yr >= right_gray.rows) continue;
      const std::uint8_t* L = left_gray.ptr<std::uint8_t>(y);
      const std::uint8_t* R = right_gray.ptr<std::uint8_t>(yr);
      for (int x = box.x; x < box.x + box.width; ++x) {
        // Inside the blob dilated by m: some pixel of the label within ±m on this row or the rows around.
        bool inside = false;
        for (int yy = std::max(0, y - m); yy <= std::min(labels_left.rows - 1, y + m) && !inside; ++yy) {
          const int* lab = labels_left.ptr<int>(yy);
          for (int xx = std::max(0, x - m); xx <= std::min(labels_left.cols - 1, x + m); ++xx)
            if (lab[xx] == b.label) {
              inside = true;
              break;
            }
        }
        if (!inside) continue;
        for (int k = 0; k <= 2 * search; ++k) {
          const int xr = x - (d0 - search + k);
          if (xr < 0 || xr >= right_gray.cols) continue;
          const double diff = static_cast<double>(L[x]) - R[xr];
          ssd[k] += diff * diff;
          ++count[k];
        }
      }
    }
    int best = -1;
    double best_v = std::numeric_limits<double>::infinity();
    double v[kMaxShifts];
    for (int k = 0; k <= 2 * search; ++k) {
      v[k] = count[k] > 0 ? ssd[k] / count[k] : std::numeric_limits<double>::infinity();
      if (v[k] < best_v) {
        best_v = v[k];
        best = k;
      }
    }
    // An interior minimum only (a minimum at the border of the search is no alignment).
    if (best <= 0 || best >= 2 * search || !std::isfinite(v[best - 1]) || !std::isfinite(v[best + 1])) continue;
    const double denom = v[best - 1] - 2 * v[best] + v[best + 1];
    const double frac = denom > 1e-12 ? 0.5 * (v[best - 1] - v[best + 1]) / denom : 0.0;
    const double d = d0 - search + best + std::clamp(frac, -0.5, 0.5);
    sb.disparity_px = d;
    sb.refined = true;
    sb.p_world_m = rig.triangulate(b.centroid_px, Eigen::Vector2d(b.centroid_px.x() - d, b.centroid_px.y()));
    const double depth = (rig.camera[0].R_cam_world * sb.p_world_m + rig.camera[0].t_cam_world_m).z();
    sb.size_m = 2.0 * std::sqrt(b.area_px / std::numbers::pi) * depth / rig.camera[0].fx;
    sb.length_m = b.length_px * depth / rig.camera[0].fx;
  }
}

}  // namespace mmmsim::tracker
