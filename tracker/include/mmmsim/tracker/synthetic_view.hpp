#pragma once
// Synthetic stereo input for tests and benchmarks that must not depend on the renderer: the hmc
// primitives drawn as flat-shaded filled silhouettes (painter's algorithm) over a plain background,
// with skin-coloured head and hands and Gaussian noise.
#include <cstdint>
#include <opencv2/core.hpp>

#include "mmmsim/tracker/hmc_body.hpp"
#include "mmmsim/tracker/stereo_camera.hpp"

namespace mmmsim::tracker {

struct SyntheticAppearance {
  cv::Scalar background_bgr{90, 110, 100};
  cv::Scalar clothing_bgr{160, 60, 40};
  cv::Scalar skin_bgr{120, 150, 210};
  bool short_sleeves = false;    ///< forearms in skin colour
  double noise_sigma = 3.0;      ///< grey levels, per channel
  std::uint64_t noise_seed = 1;
};

/// Draws the model in `pose` as seen by `camera` into a new BGR image of the camera's size.
cv::Mat drawSyntheticView(const HmcGeometry& geometry, const HmcPose& pose, const PinholeCamera& camera,
                          const SyntheticAppearance& appearance);

}  // namespace mmmsim::tracker
