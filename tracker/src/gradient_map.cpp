#include "mmmsim/tracker/gradient_map.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace mmmsim::tracker {

void GradientMap::compute(const cv::Mat& image, const GradientOptions& o) {
  CV_Assert(image.depth() == CV_8U && (image.channels() == 3 || image.channels() == 1));
  // Largest absolute gradient over the channels, per direction, then the magnitude: a colour edge
  // between two regions of equal brightness still counts.
  const int nc = image.channels();
  if (nc == 3) cv::split(image, channels_);
  for (int c = 0; c < nc; ++c) {
    const cv::Mat& ch = nc == 3 ? channels_[c] : image;
    cv::Sobel(ch, gx_, CV_32F, 1, 0, 3);
    cv::Sobel(ch, gy_, CV_32F, 0, 1, 3);
    cv::magnitude(gx_, gy_, c == 0 ? best_ : mag_);
    if (c > 0) cv::max(best_, mag_, best_);
  }
  // Sobel 3×3 has gain 4 for a unit step: g = (|∇|/4 − floor) / (saturation − floor), clamped to [0, 1].
  const double span = std::max(1.0, o.saturation - o.noise_floor);
  best_.convertTo(map_, CV_8U, 255.0 / (4.0 * span), -255.0 * o.noise_floor / span);
  if (o.blur_sigma_px > 0) cv::GaussianBlur(map_, map_, cv::Size(0, 0), o.blur_sigma_px);
}

}  // namespace mmmsim::tracker
