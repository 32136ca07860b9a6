#pragma once
// Offscreen rendering of a MuJoCo model through mjr_*: colour, metric depth and segmentation
// for one camera at a time, as OpenCV images with rows top-down (row 0 = top of the picture).
//
// Needs a current GlContext (gl_context.hpp) for its whole life, on the same thread.
// The renderer keeps its own copy of the mjModel, because the offscreen size, multisampling
// and clipping planes are fields of the model that must be set before mjr_makeContext; the
// mjData passed to render() must belong to a model of the same structure (normally the one the
// renderer was built from).
#include <mujoco/mujoco.h>

#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "mmmsim/sim/model.hpp"

namespace mmmsim::render {

struct RenderSettings {
  int width = 640;   ///< offscreen buffer and image size in pixels (fixed for the renderer's life)
  int height = 480;
  /// MSAA samples of the offscreen buffer. 0 keeps depth metric at object edges
  /// (reference B.2: with 4 samples, edge pixels are off by up to ~10 cm) and is fastest.
  int offsamples = 0;
  bool shadows = false;     ///< off by default: about 5× cheaper on software GL
  bool reflection = false;
  bool skybox = false;
  /// Near/far clipping planes in metres; ≤ 0 keeps the model's (vis.map.znear/zfar · extent).
  /// A larger near plane gives finer depth quantisation (24-bit depth buffer).
  double znear_m = 0.05;
  double zfar_m = 50.0;
  /// Visual geom groups to draw (mjvOption.geomgroup); everything else is hidden.
  std::vector<int> geom_groups = {0, 1, 2};
  int max_geoms = 2000;     ///< capacity of the mjvScene
  /// Tessellation of spheres/capsules/ellipsoids (m->vis.quality), 0 = the model's. The built-in
  /// primitive meshes are made at context creation, so this is fixed for the renderer's life.
  int numslices = 0;
  int numstacks = 0;
};

/// Which images to produce in one render() call.
struct RenderRequest {
  bool rgb = true;
  bool depth = false;
  bool segmentation = false;
};

/// Outputs; the Mats are (re)allocated once and reused across calls.
struct RenderedImages {
  cv::Mat bgr;           ///< CV_8UC3, BGR order (OpenCV's), top-down
  cv::Mat depth_m;       ///< CV_32FC1 z-depth along the optical axis in metres; 0 = no surface
  cv::Mat geom_id;       ///< CV_32SC1 mjModel geom id per pixel; −1 = background or a non-geom
};

class OffscreenRenderer {
 public:
  /// Copies `model`, applies the settings and creates the mjr context. Throws std::runtime_error
  /// when the offscreen buffer cannot be made (e.g. no GL context is current, or a size beyond
  /// the GL limits), std::invalid_argument for a size ≤ 0; everything made so far is freed.
  OffscreenRenderer(const mjModel* model, const RenderSettings& settings = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Renders fixed camera `camera_id` (mjModel camera index) of state `data`. The caller runs
  /// mj_forward (or mj_kinematics + mj_comPos + mj_camlight) first.
  void render(mjData* data, int camera_id, const RenderRequest& request, RenderedImages& out);
  /// Same for any mjvCamera (free or tracking).
  void render(mjData* data, const mjvCamera& camera, const RenderRequest& request, RenderedImages& out);

  /// Renders scene() as the caller filled it (e.g. MotionView::fillScene: several models in one
  /// scene), then calls `overlay` (mjr_overlay, mjr_rectangle, … on the offscreen buffer) and
  /// reads the colour image.
  void renderFilledScene(RenderedImages& out, const std::function<void(const mjrRect&, const mjrContext&)>& overlay = {});

  const mjModel* model() const { return model_.model(); }
  const RenderSettings& settings() const { return settings_; }
  /// Visualisation options; change them to show joints, contacts, … (viewer) before render().
  mjvOption& options() { return options_; }
  mjvScene& scene() { return scene_; }
  mjrContext& context() { return context_; }
  /// Near and far plane distances (m) used by the last render.
  double nearPlane() const;
  double farPlane() const;

 private:
  void readColour(RenderedImages& out);
  void readDepth(RenderedImages& out);
  void readSegmentation(RenderedImages& out);

  RenderSettings settings_;
  sim::ModelCopy model_;  // tuned (offscreen size, quality, clipping planes) before mjr_makeContext
  mjvOption options_{};
  mjvScene scene_{};
  mjrContext context_{};
  std::vector<unsigned char> rgb_buffer_;  // GL rows (bottom-up)
  std::vector<float> depth_buffer_;
  std::vector<int> segid_to_geom_;  // segid + 1 → mjModel geom id or −1
  cv::Mat rgb_bottom_up_;  // wraps rgb_buffer_
  cv::Mat depth_bottom_up_;
};

}  // namespace mmmsim::render
