#pragma once
// The distance cue's image processing: skin-colour segmentation in HSV, connected blobs, their
// matching between the left and right image along the epipolar lines, and triangulation to 3D.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "mmmsim/tracker/stereo_camera.hpp"

namespace mmmsim::tracker {

/// HSV thresholds in OpenCV's 8-bit ranges (H 0–180, S and V 0–255). Hue wraps: a pixel is skin
/// when H ≤ hue_high or H ≥ hue_wrap_low (hue_low > 0 cuts the reds instead). The defaults are a
/// common generic skin rule (hue 0–34°, saturation 0.23–0.68, value ≥ 0.16), which keeps
/// saturated reds and greyish floors out; the tracker narrows it to the person's skin colour on
/// the first frame (adaptedSkinOptions).
struct SkinOptions {
  int hue_low = 0;
  int hue_high = 17;
  int hue_wrap_low = 176;
  int sat_low = 58, sat_high = 173;
  int val_low = 40, val_high = 255;
  int min_area_px = 30;   ///< smaller blobs are noise
  int open_radius_px = 1; ///< morphological opening of the mask (0 = none)
  /// Morphological closing after the opening (0 = none): joins the fragments that shading and
  /// noise cut a hand into (two images cut differently, and a fragment matched with a whole hand
  /// put its depth 0.3 m off).
  int close_radius_px = 2;
  int max_blobs = 6;      ///< largest blobs kept per image
};

struct Blob {
  Eigen::Vector2d centroid_px = Eigen::Vector2d::Zero();
  double area_px = 0;
  cv::Rect box;
  /// Mean colour of its pixels (OpenCV HSV units; hue taken in (−90, 90] so reds do not wrap).
  double mean_hue = 0, mean_sat = 0, mean_val = 0;
  /// Standard deviations of hue and saturation over its pixels (same units).
  double sd_hue = 0, sd_sat = 0;
  /// Length of its major axis (px): sqrt(12·λ_max) of the pixel covariance, the length of a bar
  /// with the same second moment (a hand ≈ 0.11 H, hand and bare forearm ≈ 0.27 H).
  double length_px = 0;
  double width_px = 0;  ///< the same along the minor axis
  Eigen::Vector2d axis_px = Eigen::Vector2d::UnitX();  ///< unit direction of the major axis (image)
  /// Set by cropToCommonView (common_view.hpp): only the columns view_x_lo…view_x_hi of the blob are
  /// seen by both cameras, and its shape above is that of this part; `cut` = a border of either
  /// image cuts it.
  int view_x_lo = 0, view_x_hi = 1 << 30;
  bool cut = false;
  int label = 0;  ///< its label in SkinScratch::labels
};

/// Sums over a blob's pixels of their offsets (dx, dy) from a fixed corner and of the offsets'
/// products: the centroid and the second moments, from which its shape follows.
struct BlobMoments {
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  int n = 0;
  void add(double dx, double dy) {
    sx += dx;
    sy += dy;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
    ++n;
  }
  /// Mean offset (n > 0).
  Eigen::Vector2d mean() const { return {sx / n, sy / n}; }
  /// Sets b.length_px, b.width_px and b.axis_px from the pixel covariance (n > 0).
  void setShape(Blob& b) const;
};

/// Per-image scratch so that repeated calls do not reallocate.
struct SkinScratch {
  cv::Mat hsv, mask, labels, stats, centroids, kernel, close_kernel;
};

/// Skin blobs of one BGR image, largest first.
std::vector<Blob> findSkinBlobs(const cv::Mat& image_bgr, const SkinOptions& options, SkinScratch& scratch);

/// Thresholds narrowed to one person's skin colour (e.g. the head blob's): hue within
/// ±max(min_hue_tolerance, spread·sd_hue) of its mean, saturation within ±max(min_sat_tolerance,
/// spread·sd_sat), never wider than `generic`. The spread term keeps the band as wide as the
/// person's own colour scatter (dark or dimly lit skin has a noisy hue; a fixed ±5 band cut such
/// heads and hands into fragments with depth errors of 0.2 m).
SkinOptions adaptedSkinOptions(const SkinOptions& generic, const Blob& reference, int min_hue_tolerance = 5,
                               int min_sat_tolerance = 45, double spread = 3.0);

struct StereoMatchOptions {
  double max_epipolar_px = 4.0;     ///< plus 0.25 × sqrt(area) for large blobs
  double max_area_ratio = 2.5;
  double min_depth_m = 0.5, max_depth_m = 8.0;
};

/// A blob seen in both images and triangulated.
struct StereoBlob {
  Eigen::Vector3d p_world_m = Eigen::Vector3d::Zero();
  Blob left, right;
  double epipolar_px = 0;
  double size_m = 0;  ///< equivalent diameter at its depth (2·sqrt(area/π)·depth/f)
  double length_m = 0;  ///< major-axis length at its depth (Blob::length_px·depth/f)
  /// Disparity used for p_world_m (px, left u − right u); refined by refineDisparities.
  double disparity_px = 0;
  bool refined = false;  ///< disparity_px comes from the image correlation
};

/// Matches the (up to 5 largest) blobs one-to-one and triangulates them: of all matchings of pairs
/// that pass the epipolar, size and depth tests, the one with most pairs and then the smallest
/// cost (epipolar distance, area and box-shape differences, left-right order changes).
std::vector<StereoBlob> matchStereoBlobs(const StereoRig& rig, const std::vector<Blob>& left, const std::vector<Blob>& right,
                                         const StereoMatchOptions& options);

struct DisparityOptions {
  /// The tracker refines the head measurement only: hands in front of the body are worse with it
  /// (their dilated outline mixes in the shirt behind them, at another disparity).
  bool enabled = true;
  int search_px = 3;    ///< ± around the centroid disparity
  int margin_px = 2;    ///< the blob mask is dilated by this much (its outline carries the signal)
  int max_pixels = 6000;  ///< larger blobs are subsampled (every k-th row)
  double min_area_px = 0;  ///< smaller blobs are left as they are
};

/// Only for a rectified rig (same intrinsics, R = I, T along x): replaces each blob's centroid
/// disparity by the one that best aligns its pixels (grey levels under the dilated left mask,
/// sum of squared differences over integer shifts, parabola through the minimum for the
/// sub-pixel part), and re-triangulates from the left centroid. The centroids of two masks carry
/// their segmentation noise (±0.3 px, i.e. ±40 mm at 2.6 m with an 0.09 m baseline); the
/// alignment of the whole region is several times less noisy. `labels_left` are the left
/// image's component labels (SkinScratch::labels) that Blob::label refers to.
void refineDisparities(const StereoRig& rig, const cv::Mat& left_gray, const cv::Mat& right_gray, const cv::Mat& labels_left,
                       std::vector<StereoBlob>& blobs, const DisparityOptions& options);

/// True when the rig is rectified as refineDisparities needs.
bool isRectified(const StereoRig& rig);

/// Distance (px) of the right pixel from the epipolar line of the left pixel.
double epipolarDistancePx(const StereoRig& rig, const Eigen::Vector2d& pixel_left, const Eigen::Vector2d& pixel_right);

}  // namespace mmmsim::tracker
