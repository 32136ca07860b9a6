#pragma once
// A picture of a model in its zero pose (`mmmsim render-model`): the model's own geoms and
// colours on a floor under its lowest point, a gradient sky, a three-quarter front view framing
// the whole model (free camera, 4× multisampling).
#include <opencv2/core.hpp>

#include "mmmsim/models/model_description.hpp"
#include "mmmsim/render/gl_context.hpp"

namespace mmmsim::render {

struct PictureOptions {
  int width = 640, height = 480;
  double azimuth_deg = -125;   ///< MuJoCo free-camera azimuth; −90 looks at the model's front (+y side)
  double elevation_deg = -12;
  GlBackend backend = GlBackend::Auto;
};

/// BGR image (CV_8UC3) of the description's zero pose (all qpos 0).
cv::Mat renderModelPicture(const models::ModelDescription& description, const PictureOptions& options = {});

}  // namespace mmmsim::render
