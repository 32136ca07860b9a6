// The interactive viewer window and the headless video recorder (see viewer.hpp).
#include "mmmsim/render/viewer.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "mmmsim/core/motion.hpp"
#include "mmmsim/render/offscreen_renderer.hpp"

namespace mmmsim::render {
namespace {

constexpr int kBarHeight = 24;  // timeline bar at the bottom, window pixels
const char* kHelp =
    "Space\nLeft/Right\nDown/Up\nHome/End\nbar\nmouse\nC\nR\nQ";
const char* kHelpWhat = "play / pause\n1 frame\n10 frames\nfirst / last\nscrub\nrotate, pan, zoom\ncollisions\ncamera\nquit";

void drawOverlay(const MotionView& view, bool playing, bool help, const mjrRect& viewport, const mjrContext& con) {
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, (view.statusLine() + (playing ? "  playing" : "  paused")).c_str(),
              view.collisionText().c_str(), &con);
  if (help) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, viewport, kHelp, kHelpWhat, &con);
  const mjrRect bar{viewport.left, viewport.bottom, viewport.width, kBarHeight};
  mjr_rectangle(bar, 0.15f, 0.15f, 0.15f, 0.85f);
  const double fraction = view.frameCount() > 1 ? static_cast<double>(view.frame()) / (view.frameCount() - 1) : 1.0;
  const mjrRect done{bar.left, bar.bottom, std::max(2, static_cast<int>(fraction * bar.width)), kBarHeight};
  mjr_rectangle(done, 0.95f, 0.65f, 0.15f, 0.9f);
}

struct WindowState {
  MotionView* view = nullptr;
  mjvCamera camera{};
  mjvOption option{};
  mjvScene scene{};
  bool playing = true;
  bool help = true;
  double play_ms = 0;  // position in the motion (ms since its first frame)
  bool left = false, right = false, scrubbing = false;
  double last_x = 0, last_y = 0;
};

void seek(WindowState& s, int frame) {
  s.view->setFrame(frame);
  s.play_ms = s.view->timeMs(s.view->frame()) - s.view->timeMs(0);
}

void scrubTo(GLFWwindow* w, WindowState& s, double x) {
  int width = 0, height = 0;
  glfwGetWindowSize(w, &width, &height);
  const double fraction = std::clamp(x / std::max(width, 1), 0.0, 1.0);
  seek(s, static_cast<int>(std::lround(fraction * (s.view->frameCount() - 1))));
}

void onKey(GLFWwindow* w, int key, int, int action, int) {
  if (action == GLFW_RELEASE) return;
  auto& s = *static_cast<WindowState*>(glfwGetWindowUserPointer(w));
  const int f = s.view->frame();
  switch (key) {
    case GLFW_KEY_SPACE: s.playing = !s.playing; break;
    case GLFW_KEY_RIGHT: s.playing = false; seek(s, f + 1); break;
    case GLFW_KEY_LEFT: s.playing = false; seek(s, f - 1); break;
    case GLFW_KEY_UP: s.playing = false; seek(s, f + 10); break;
    case GLFW_KEY_DOWN: s.playing = false; seek(s, f - 10); break;
    case GLFW_KEY_HOME: seek(s, 0); break;
    case GLFW_KEY_END: seek(s, s.view->frameCount() - 1); break;
    case GLFW_KEY_R: s.view->frameCamera(s.camera); break;
    case GLFW_KEY_H: s.help = !s.help; break;
    case GLFW_KEY_C: s.view->setHighlight(!s.view->highlight()); break;
    case GLFW_KEY_Q:
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(w, GLFW_TRUE); break;
    default: break;
  }
}

void onButton(GLFWwindow* w, int button, int action, int) {
  auto& s = *static_cast<WindowState*>(glfwGetWindowUserPointer(w));
  double x, y;
  glfwGetCursorPos(w, &x, &y);
  int width = 0, height = 0;
  glfwGetWindowSize(w, &width, &height);
  const bool press = action == GLFW_PRESS;
  if (button == GLFW_MOUSE_BUTTON_LEFT) {
    s.scrubbing = press && y >= height - kBarHeight;
    s.left = press && !s.scrubbing;
    if (s.scrubbing) scrubTo(w, s, x);
  }
  if (button == GLFW_MOUSE_BUTTON_RIGHT) s.right = press;
  s.last_x = x;
  s.last_y = y;
}

void onMove(GLFWwindow* w, double x, double y) {
  auto& s = *static_cast<WindowState*>(glfwGetWindowUserPointer(w));
  int width = 0, height = 0;
  glfwGetWindowSize(w, &width, &height);
  if (s.scrubbing) {
    scrubTo(w, s, x);
  } else if (s.left || s.right) {
    const double dx = (x - s.last_x) / std::max(height, 1), dy = (y - s.last_y) / std::max(height, 1);
    mjv_moveCamera(s.view->primaryModel(), s.left ? mjMOUSE_ROTATE_V : mjMOUSE_MOVE_V, dx, dy, &s.scene, &s.camera);
  }
  s.last_x = x;
  s.last_y = y;
}

void onScroll(GLFWwindow* w, double, double dy) {
  auto& s = *static_cast<WindowState*>(glfwGetWindowUserPointer(w));
  mjv_moveCamera(s.view->primaryModel(), mjMOUSE_ZOOM, 0, -0.05 * dy, &s.scene, &s.camera);
}

/// The motion frame shown at `ms` after the first frame (last frame with timestamp ≤ that time).
int frameAt(const MotionView& view, double ms) {
  const double t = view.timeMs(0) + ms;
  int lo = 0, hi = view.frameCount() - 1;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (view.timeMs(mid) <= t + 1e-9) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

}  // namespace

void runViewer(MotionView& view, const ViewerOptions& options) {
  if (resolveGlBackend(options.backend) != GlBackend::Glfw)
    throw std::runtime_error("the viewer window needs GLFW (an X display); use --video to record headless");
  GlWindowOptions window;
  window.visible = true;
  window.width = options.width;
  window.height = options.height;
  window.title = "mmmsim view";
  auto gl = GlContext::create(GlBackend::Glfw, window);
  GLFWwindow* w = gl->window();

  WindowState s;
  s.view = &view;
  mjv_defaultOption(&s.option);
  mjv_defaultScene(&s.scene);
  mjv_makeScene(view.primaryModel(), &s.scene, 6000);
  mjrContext con;
  mjr_defaultContext(&con);
  mjr_makeContext(view.primaryModel(), &con, mjFONTSCALE_150);
  view.frameCamera(s.camera);
  glfwSetWindowUserPointer(w, &s);
  glfwSetKeyCallback(w, onKey);
  glfwSetMouseButtonCallback(w, onButton);
  glfwSetCursorPosCallback(w, onMove);
  glfwSetScrollCallback(w, onScroll);

  auto last = std::chrono::steady_clock::now();
  const double duration_ms = view.timeMs(view.frameCount() - 1) - view.timeMs(0);
  for (int drawn = 0; !glfwWindowShouldClose(w); ++drawn) {
    if (options.quit_after_frames > 0 && drawn >= options.quit_after_frames) break;
    const auto now = std::chrono::steady_clock::now();
    const double dt_ms = std::chrono::duration<double, std::milli>(now - last).count();
    last = now;
    if (s.playing) {
      s.play_ms += dt_ms * options.speed;
      if (s.play_ms > duration_ms) s.play_ms = 0;  // loop
      view.setFrame(frameAt(view, s.play_ms));
    }
    int width = 0, height = 0;
    glfwGetFramebufferSize(w, &width, &height);
    const mjrRect viewport{0, 0, width, height};
    mjr_setBuffer(mjFB_WINDOW, &con);
    view.fillScene(s.option, s.camera, s.scene);
    mjr_render(viewport, &s.scene, &con);
    drawOverlay(view, s.playing, s.help, viewport, con);
    glfwSwapBuffers(w);
    glfwPollEvents();
  }
  glfwSetWindowUserPointer(w, nullptr);
  mjr_freeContext(&con);
  mjv_freeScene(&s.scene);
}

namespace {
/// The headless renderer's settings for the view (video and single frames alike).
RenderSettings offscreenSettings(const ViewerOptions& options) {
  RenderSettings settings;
  settings.width = options.width;
  settings.height = options.height;
  settings.offsamples = 4;
  settings.skybox = true;
  settings.max_geoms = 6000;
  return settings;
}
}  // namespace

cv::Mat renderViewFrame(MotionView& view, int frame, const ViewerOptions& options) {
  auto gl = GlContext::create(options.backend);
  OffscreenRenderer renderer(view.primaryModel(), offscreenSettings(options));
  mjvOption option;
  mjv_defaultOption(&option);
  mjvCamera camera;
  view.setFrame(frame);
  view.frameCamera(camera);
  view.fillScene(option, camera, renderer.scene());
  RenderedImages images;
  renderer.renderFilledScene(images, [&](const mjrRect& viewport, const mjrContext& con) { drawOverlay(view, true, false, viewport, con); });
  return images.bgr.clone();
}

int recordVideo(MotionView& view, const std::filesystem::path& path, const ViewerOptions& options, double fps) {
  if (fps <= 0) {
    const double duration_ms = view.timeMs(view.frameCount() - 1) - view.timeMs(0);
    fps = view.frameCount() > 1 ? 1000.0 * (view.frameCount() - 1) / duration_ms : 30.0;
    fps = std::min(fps, 60.0);
  }
  const std::string ext = path.extension().string();
  int fourcc = 0;
  if (ext == ".mp4") fourcc = cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  else if (ext == ".avi") fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  else throw std::invalid_argument("video file must end in .mp4 or .avi: " + path.string());
  // A temporary file in the same folder with the same extension (the container follows it).
  std::filesystem::path partial = path;
  partial.replace_filename(path.stem().string() + ".partial" + ext);

  auto gl = GlContext::create(options.backend);
  OffscreenRenderer renderer(view.primaryModel(), offscreenSettings(options));
  cv::VideoWriter writer(partial.string(), fourcc, fps, cv::Size(options.width, options.height));
  if (!writer.isOpened()) throw std::runtime_error("OpenCV cannot open a video writer for " + path.string());
  mjvOption option;
  mjv_defaultOption(&option);
  mjvCamera camera;
  const double duration_ms = view.timeMs(view.frameCount() - 1) - view.timeMs(0);
  const int frames = static_cast<int>(std::floor(duration_ms * fps / 1000.0 + 1e-9)) + 1;
  RenderedImages images;
  try {
    for (int k = 0; k < frames; ++k) {
      view.setFrame(frameAt(view, 1000.0 * k / fps));
      view.frameCamera(camera);
      view.fillScene(option, camera, renderer.scene());
      renderer.renderFilledScene(images, [&](const mjrRect& viewport, const mjrContext& con) {
        drawOverlay(view, true, false, viewport, con);
      });
      writer.write(images.bgr);
    }
    writer.release();
    std::filesystem::rename(partial, path);
  } catch (...) {
    writer.release();
    std::filesystem::remove(partial);
    throw;
  }
  return frames;
}

}  // namespace mmmsim::render
