// Offscreen colour / depth / segmentation rendering through mjr_* (see offscreen_renderer.hpp).
#include "mmmsim/render/offscreen_renderer.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace mmmsim::render {

namespace {

const RenderSettings& checkedSettings(const RenderSettings& settings) {
  if (settings.width <= 0 || settings.height <= 0) throw std::invalid_argument("render size must be positive");
  return settings;
}

/// The renderer's model settings: offscreen size, quality and clipping planes.
void tuneForRendering(mjModel& m, const RenderSettings& settings) {
  m.vis.global.offwidth = settings.width;
  m.vis.global.offheight = settings.height;
  m.vis.quality.offsamples = settings.offsamples;
  if (settings.numslices > 0) m.vis.quality.numslices = settings.numslices;
  if (settings.numstacks > 0) m.vis.quality.numstacks = settings.numstacks;
  const double extent = m.stat.extent > 0 ? m.stat.extent : 1.0;
  if (settings.znear_m > 0) m.vis.map.znear = static_cast<float>(settings.znear_m / extent);
  if (settings.zfar_m > 0) m.vis.map.zfar = static_cast<float>(settings.zfar_m / extent);
}

/// While alive, a MuJoCo error (mju_error, e.g. an offscreen framebuffer beyond the GL limits)
/// throws std::runtime_error instead of ending the process; the previous handler is restored.
/// mju_user_error is global: renderers are made on their GL thread, one at a time.
class ThrowOnMujocoError {
 public:
  ThrowOnMujocoError() : previous_(mju_user_error) {
    mju_user_error = [](const char* message) { throw std::runtime_error(std::string("MuJoCo: ") + message); };
  }
  ~ThrowOnMujocoError() { mju_user_error = previous_; }
  ThrowOnMujocoError(const ThrowOnMujocoError&) = delete;
  ThrowOnMujocoError& operator=(const ThrowOnMujocoError&) = delete;

 private:
  void (*previous_)(const char*);
};

}  // namespace

OffscreenRenderer::OffscreenRenderer(const mjModel* model, const RenderSettings& settings)
    : settings_(checkedSettings(settings)),
      model_(*model, "the model to render", [&settings](mjModel& m) { tuneForRendering(m, settings); }, sim::ModelCopy::WithData::No) {
  // The scene and the context are freed here if the constructor throws (the model copy frees itself).
  struct FreeOnThrow {
    OffscreenRenderer& r;
    bool armed = true;
    ~FreeOnThrow() {
      if (!armed) return;
      mjr_freeContext(&r.context_);
      mjv_freeScene(&r.scene_);
    }
  } guard{*this};
  const ThrowOnMujocoError throw_on_error;
  mjv_defaultOption(&options_);
  for (int g = 0; g < mjNGROUP; ++g) {
    options_.geomgroup[g] = 0;
    options_.sitegroup[g] = 0;
  }
  for (int g : settings.geom_groups)
    if (g >= 0 && g < mjNGROUP) options_.geomgroup[g] = 1;

  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  mjv_makeScene(model_.model(), &scene_, settings.max_geoms);
  mjr_makeContext(model_.model(), &context_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN || context_.offWidth < settings.width ||
      context_.offHeight < settings.height)
    throw std::runtime_error("cannot create a " + std::to_string(settings.width) + "x" + std::to_string(settings.height) +
                             " offscreen buffer (got " + std::to_string(context_.offWidth) + "x" +
                             std::to_string(context_.offHeight) + ")");
  scene_.flags[mjRND_SHADOW] = settings.shadows;
  scene_.flags[mjRND_REFLECTION] = settings.reflection;
  scene_.flags[mjRND_SKYBOX] = settings.skybox;

  const size_t pixels = static_cast<size_t>(settings.width) * settings.height;
  rgb_buffer_.resize(3 * pixels);
  depth_buffer_.resize(pixels);
  rgb_bottom_up_ = cv::Mat(settings.height, settings.width, CV_8UC3, rgb_buffer_.data());
  depth_bottom_up_ = cv::Mat(settings.height, settings.width, CV_32FC1, depth_buffer_.data());
  guard.armed = false;
}

OffscreenRenderer::~OffscreenRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

double OffscreenRenderer::nearPlane() const { return model_.model()->vis.map.znear * model_.model()->stat.extent; }
double OffscreenRenderer::farPlane() const { return model_.model()->vis.map.zfar * model_.model()->stat.extent; }

void OffscreenRenderer::render(mjData* data, int camera_id, const RenderRequest& request, RenderedImages& out) {
  if (camera_id < 0 || camera_id >= model_.model()->ncam)
    throw std::out_of_range("camera id " + std::to_string(camera_id) + " out of range (model has " +
                            std::to_string(model_.model()->ncam) + " cameras)");
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FIXED;
  camera.fixedcamid = camera_id;
  render(data, camera, request, out);
}

void OffscreenRenderer::render(mjData* data, const mjvCamera& camera, const RenderRequest& request,
                               RenderedImages& out) {
  mjvCamera cam = camera;  // mjv_updateScene takes a non-const camera
  mjv_updateScene(model_.model(), data, &options_, nullptr, &cam, mjCAT_ALL, &scene_);
  const mjrRect viewport{0, 0, settings_.width, settings_.height};
  if (request.rgb || request.depth) {
    scene_.flags[mjRND_SEGMENT] = 0;
    scene_.flags[mjRND_IDCOLOR] = 0;
    mjr_render(viewport, &scene_, &context_);
    mjr_readPixels(request.rgb ? rgb_buffer_.data() : nullptr, request.depth ? depth_buffer_.data() : nullptr,
                   viewport, &context_);
    if (request.rgb) readColour(out);
    if (request.depth) readDepth(out);
  }
  if (request.segmentation) {
    scene_.flags[mjRND_SEGMENT] = 1;
    scene_.flags[mjRND_IDCOLOR] = 1;
    mjr_render(viewport, &scene_, &context_);
    mjr_readPixels(rgb_buffer_.data(), nullptr, viewport, &context_);
    scene_.flags[mjRND_SEGMENT] = 0;
    scene_.flags[mjRND_IDCOLOR] = 0;
    readSegmentation(out);
  }
}

void OffscreenRenderer::renderFilledScene(RenderedImages& out,
                                          const std::function<void(const mjrRect&, const mjrContext&)>& overlay) {
  const mjrRect viewport{0, 0, settings_.width, settings_.height};
  scene_.flags[mjRND_SEGMENT] = 0;
  scene_.flags[mjRND_IDCOLOR] = 0;
  mjr_render(viewport, &scene_, &context_);
  if (overlay) overlay(viewport, context_);
  mjr_readPixels(rgb_buffer_.data(), nullptr, viewport, &context_);
  readColour(out);
}

void OffscreenRenderer::readColour(RenderedImages& out) {
  out.bgr.create(settings_.height, settings_.width, CV_8UC3);
  // GL rows are bottom-up and RGB; flip and swap in two passes over 0.9 MB.
  cv::flip(rgb_bottom_up_, out.bgr, 0);
  cv::cvtColor(out.bgr, out.bgr, cv::COLOR_RGB2BGR);
}

void OffscreenRenderer::readDepth(RenderedImages& out) {
  out.depth_m.create(settings_.height, settings_.width, CV_32FC1);
  // Depth buffer value d in [0, 1] (standard glFrustum, no reversed Z in 2.2.2) to z-depth:
  // z = n·f / (f − d·(f − n)); d = 1 is the far plane / background.
  const double n = nearPlane(), f = farPlane();
  const int H = settings_.height, W = settings_.width;
  for (int v = 0; v < H; ++v) {
    const float* src = depth_buffer_.data() + static_cast<size_t>(H - 1 - v) * W;
    float* dst = out.depth_m.ptr<float>(v);
    for (int u = 0; u < W; ++u) {
      const double d = src[u];
      dst[u] = d >= 1.0 ? 0.0f : static_cast<float>(n * f / (f - d * (f - n)));
    }
  }
}

void OffscreenRenderer::readSegmentation(RenderedImages& out) {
  out.geom_id.create(settings_.height, settings_.width, CV_32SC1);
  // Pixel colour R + 256·G + 65536·B = segid + 1 (0 = background); segid indexes scene_.geoms.
  segid_to_geom_.assign(static_cast<size_t>(scene_.maxgeom) + 1, -1);
  for (int i = 0; i < scene_.ngeom; ++i) {
    const mjvGeom& g = scene_.geoms[i];
    if (g.segid >= 0 && g.segid < scene_.maxgeom && g.objtype == mjOBJ_GEOM)
      segid_to_geom_[static_cast<size_t>(g.segid) + 1] = g.objid;
  }
  const int H = settings_.height, W = settings_.width;
  for (int v = 0; v < H; ++v) {
    const unsigned char* src = rgb_buffer_.data() + static_cast<size_t>(H - 1 - v) * W * 3;
    int* dst = out.geom_id.ptr<int>(v);
    for (int u = 0; u < W; ++u) {
      const unsigned id = src[3 * u] + 256u * src[3 * u + 1] + 65536u * src[3 * u + 2];
      dst[u] = id < segid_to_geom_.size() ? segid_to_geom_[id] : -1;
    }
  }
}

}  // namespace mmmsim::render
