#include "mmmsim/tracker/common_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mmmsim::tracker {

bool remeasureBlobShape(Blob& b, const cv::Mat& labels) {
  CV_Assert(labels.type() == CV_32S);
  const int x0 = std::max(b.box.x, b.view_x_lo), x1 = std::min(b.box.x + b.box.width - 1, b.view_x_hi);
  BlobMoments m;
  int min_x = 1 << 30, max_x = -1, min_y = 1 << 30, max_y = -1;
  for (int y = b.box.y; y < b.box.y + b.box.height; ++y) {
    const int* lab = labels.ptr<int>(y);
    for (int x = x0; x <= x1; ++x) {
      if (lab[x] != b.label) continue;
      m.add(x - b.box.x, y - b.box.y);
      min_x = std::min(min_x, x);
      max_x = std::max(max_x, x);
      min_y = std::min(min_y, y);
      max_y = std::max(max_y, y);
    }
  }
  if (m.n == 0) return false;
  const Eigen::Vector2d mean = m.mean();
  b.centroid_px = {b.box.x + mean.x(), b.box.y + mean.y()};
  b.area_px = m.n;
  m.setShape(b);
  b.box = cv::Rect(min_x, min_y, max_x - min_x + 1, max_y - min_y + 1);
  return true;
}

void cropToCommonView(const StereoRig& rig, std::vector<Blob>& left, std::vector<Blob>& right, const cv::Mat& labels_left,
                      const cv::Mat& labels_right, const CommonViewOptions& o) {
  if (!isRectified(rig)) return;
  const int W = rig.camera[0].width;
  const double fb = rig.camera[0].fx * rig.baseline_m;
  const double d_min = fb / o.max_depth_m, d_max = fb / o.min_depth_m;
  auto rowsOverlap = [](const Blob& a, const Blob& b) {
    const int lo = std::max(a.box.y, b.box.y), hi = std::min(a.box.y + a.box.height, b.box.y + b.box.height);
    return hi - lo >= 0.5 * std::min(a.box.height, b.box.height);
  };
  // `cut_blob` is at the border of its image; `others` are the other image's blobs. `right_border`:
  // the left image's right border (the partner is in the right image and keeps columns ≤ W − 1 − d);
  // otherwise the right image's left border (the partner is in the left image, columns ≥ d).
  auto crop = [&](Blob& cut_blob, std::vector<Blob>& others, const cv::Mat& labels_others, bool right_border) {
    int best = -1;
    double best_cost = std::numeric_limits<double>::infinity();
    double best_d = 0;
    for (size_t j = 0; j < others.size(); ++j) {
      const Blob& b = others[j];
      if (!rowsOverlap(cut_blob, b)) continue;
      // Disparity from the uncut edges (left edges at the right border, right edges at the left one).
      const double d = right_border ? cut_blob.box.x - b.box.x
                                    : b.box.x + b.box.width - (cut_blob.box.x + cut_blob.box.width);
      if (d < d_min || d > d_max) continue;
      const double cost = std::abs(cut_blob.box.y - b.box.y) + std::abs(cut_blob.box.height - b.box.height);
      if (cost < best_cost) {
        best_cost = cost;
        best = static_cast<int>(j);
        best_d = d;
      }
    }
    if (best < 0) return;
    Blob& partner = others[static_cast<size_t>(best)];
    Blob cropped = partner;
    if (right_border)
      cropped.view_x_hi = std::min(cropped.view_x_hi, W - 1 - static_cast<int>(std::lround(best_d)));
    else
      cropped.view_x_lo = std::max(cropped.view_x_lo, static_cast<int>(std::lround(best_d)));
    if (!remeasureBlobShape(cropped, labels_others)) return;
    cropped.cut = true;
    partner = cropped;
    cut_blob.cut = true;
  };
  for (Blob& a : left)
    if (a.box.x + a.box.width > W - o.border_px) crop(a, right, labels_right, true);
  for (Blob& b : right)
    if (b.box.x < o.border_px) crop(b, left, labels_left, false);
}

}  // namespace mmmsim::tracker
