// Highlighted pose pictures for reports (see pose_picture.hpp).
#include "mmmsim/render/pose_picture.hpp"

#include <opencv2/core.hpp>
#include <set>
#include <stdexcept>

#include "mmmsim/render/async_png_writer.hpp"
#include "mmmsim/render/gl_context.hpp"
#include "mmmsim/render/offscreen_renderer.hpp"
#include "mmmsim/sim/model.hpp"

namespace mmmsim::render {
namespace {

// Hot geoms red; other collision geoms (group 0) pale and see-through, so the red ones show.
void colourGeoms(mjModel& m, const std::set<int>& hot) {
  for (int g = 0; g < m.ngeom; ++g) {
    float* rgba = m.geom_rgba + 4 * g;
    if (hot.count(g)) {
      rgba[0] = 0.95f, rgba[1] = 0.1f, rgba[2] = 0.1f, rgba[3] = 1.0f;
    } else if (m.geom_group[g] == 0) {
      rgba[0] = rgba[1] = rgba[2] = 0.8f;
      rgba[3] = 0.45f;
    }
  }
}

}  // namespace

std::string renderPosesPng(const mjModel& model, const std::vector<PoseView>& views, int width, int height) {
  if (views.empty()) throw std::invalid_argument("renderPosesPng: no view");
  auto gl = GlContext::create(GlBackend::Auto);
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.offsamples = 4;
  std::vector<cv::Mat> images;
  for (const PoseView& view : views) {
    if (view.qpos.size() != model.nq) throw std::invalid_argument("renderPosesPng: qpos size differs from the model's nq");
    const std::set<int> hot(view.hot_geoms.begin(), view.hot_geoms.end());
    sim::ModelCopy copy(model, "picture model", [&hot](mjModel& m) { colourGeoms(m, hot); });
    mjData* d = copy.data();
    for (int i = 0; i < model.nq; ++i) d->qpos[i] = view.qpos[i];
    mj_kinematics(copy.model(), d);
    mj_comPos(copy.model(), d);
    mj_camlight(copy.model(), d);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    if (view.lookat_m) {
      centre = *view.lookat_m;
    } else if (!hot.empty()) {
      for (int g : hot) centre += Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g);
      centre /= static_cast<double>(hot.size());
    } else if (model.nbody > 1) {
      centre = Eigen::Map<const Eigen::Vector3d>(d->subtree_com + 3 * 1);
    }
    OffscreenRenderer renderer(copy.model(), settings);
    RenderedImages rendered;
    mjvCamera cam;
    mjv_defaultCamera(&cam);
    cam.type = mjCAMERA_FREE;
    for (int i = 0; i < 3; ++i) cam.lookat[i] = centre[i];
    cam.distance = view.distance_m;
    cam.azimuth = view.azimuth_deg;
    cam.elevation = view.elevation_deg;
    renderer.render(d, cam, RenderRequest{}, rendered);
    images.push_back(rendered.bgr.clone());
  }
  cv::Mat all;
  cv::hconcat(images, all);
  std::vector<unsigned char> png;
  encodePng(all, png);
  return std::string(png.begin(), png.end());
}

}  // namespace mmmsim::render
