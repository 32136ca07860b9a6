#pragma once
// The gradient cue's input: a gradient-magnitude map of one image, normalised to [0, 1] and stored
// as 8 bit (0 ↔ 0, 255 ↔ 1), optionally widened by a blur so that contours a few pixels off still
// score. The colour gradient is the largest Sobel magnitude of the three channels.
#include <cstdint>
#include <opencv2/core.hpp>

namespace mmmsim::tracker {

struct GradientOptions {
  /// Edge contrast (grey-level step across the edge) that maps to 1; larger steps saturate.
  double saturation = 60.0;
  /// Gaussian blur sigma in pixels applied after normalising (0 = none).
  double blur_sigma_px = 1.5;
  /// Steps below this many grey levels count as 0 (image noise).
  double noise_floor = 6.0;
};

class GradientMap {
 public:
  /// `image_bgr`: 8-bit, 3 channels (or 1 channel gray).
  void compute(const cv::Mat& image_bgr, const GradientOptions& options);

  int width() const { return map_.cols; }
  int height() const { return map_.rows; }
  /// Value at the nearest pixel in [0, 255]; 0 outside the image.
  std::uint8_t at(double u, double v) const {
    const int x = static_cast<int>(u + 0.5), y = static_cast<int>(v + 0.5);
    if (x < 0 || y < 0 || x >= map_.cols || y >= map_.rows) return 0;
    return map_.ptr<std::uint8_t>(y)[x];
  }
  const cv::Mat& image() const { return map_; }

 private:
  cv::Mat map_;  ///< CV_8UC1
  cv::Mat gx_, gy_, mag_, best_, channels_[3];  // scratch, reused between frames
};

}  // namespace mmmsim::tracker
