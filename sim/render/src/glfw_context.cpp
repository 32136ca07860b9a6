// GLFW back end: a hidden (or visible) window whose context MuJoCo renders into. GLFW is
// initialised once per process and terminated when the last window closes.
#include <GLFW/glfw3.h>

#include <mutex>
#include <stdexcept>
#include <string>

#include "gl_backends.hpp"

namespace mmmsim::render::detail {
namespace {

std::mutex g_glfw_mutex;
int g_glfw_users = 0;
std::string g_glfw_last_error;

void onGlfwError(int code, const char* description) {
  g_glfw_last_error = "GLFW error " + std::to_string(code) + ": " + (description ? description : "");
}

class GlfwContext final : public GlContext {
 public:
  explicit GlfwContext(const GlWindowOptions& options) {
    std::lock_guard lock(g_glfw_mutex);
    glfwSetErrorCallback(onGlfwError);
    if (g_glfw_users == 0 && !glfwInit()) {
      throw std::runtime_error("cannot initialise GLFW (" + g_glfw_last_error +
                               "); is an X server running? Try xvfb-run -a or --gl egl");
    }
    ++g_glfw_users;
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_DOUBLEBUFFER, options.visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SAMPLES, 0);
    window_ = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (!window_) {
      release();
      throw std::runtime_error("cannot create a GLFW window (" + g_glfw_last_error + ")");
    }
    glfwMakeContextCurrent(window_);
    if (options.visible) glfwSwapInterval(1);
  }
  ~GlfwContext() override {
    std::lock_guard lock(g_glfw_mutex);
    if (glfwGetCurrentContext() == window_) glfwMakeContextCurrent(nullptr);
    glfwDestroyWindow(window_);
    release();
  }
  void makeCurrent() override { glfwMakeContextCurrent(window_); }
  GlBackend backend() const override { return GlBackend::Glfw; }
  GLFWwindow* window() override { return window_; }

 private:
  static void release() {
    if (--g_glfw_users == 0) glfwTerminate();
  }
  GLFWwindow* window_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> createGlfwContext(const GlWindowOptions& options) {
  return std::make_unique<GlfwContext>(options);
}

}  // namespace mmmsim::render::detail
