// EGL back end without any surface (Mesa's surfaceless platform): no X server needed.
// libEGL is opened with dlopen(RTLD_GLOBAL) so that MuJoCo's GL loader, which looks for
// eglGetProcAddress in the global symbol table at mjr_makeContext, finds it only when this
// back end is in use.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "gl_backends.hpp"

namespace mmmsim::render::detail {
namespace {

/// The EGL entry points this back end calls, resolved from the dlopen'ed library.
struct EglApi {
  void* library = nullptr;
  PFNEGLGETDISPLAYPROC getDisplay = nullptr;
  PFNEGLINITIALIZEPROC initialize = nullptr;
  PFNEGLCHOOSECONFIGPROC chooseConfig = nullptr;
  PFNEGLBINDAPIPROC bindApi = nullptr;
  PFNEGLCREATECONTEXTPROC createContext = nullptr;
  PFNEGLMAKECURRENTPROC makeCurrent = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroyContext = nullptr;
  PFNEGLTERMINATEPROC terminate = nullptr;
  PFNEGLGETERRORPROC getError = nullptr;
};

const EglApi& eglApi() {
  static const EglApi api = [] {
    EglApi a;
    a.library = dlopen("libEGL.so.1", RTLD_NOW | RTLD_GLOBAL);
    if (!a.library) {
      const char* why = dlerror();
      throw std::runtime_error(std::string("cannot load libEGL.so.1: ") + (why ? why : "unknown"));
    }
    auto load = [&](auto& fn, const char* name) {
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(a.library, name));
      if (!fn) throw std::runtime_error(std::string("libEGL.so.1 lacks ") + name);
    };
    load(a.getDisplay, "eglGetDisplay");
    load(a.initialize, "eglInitialize");
    load(a.chooseConfig, "eglChooseConfig");
    load(a.bindApi, "eglBindAPI");
    load(a.createContext, "eglCreateContext");
    load(a.makeCurrent, "eglMakeCurrent");
    load(a.destroyContext, "eglDestroyContext");
    load(a.terminate, "eglTerminate");
    load(a.getError, "eglGetError");
    return a;
  }();
  return api;
}

std::string eglFailure(const EglApi& egl, const char* what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(egl.getError()));
  return std::string("EGL: ") + what + " failed (error " + code + ")";
}

class EglContext final : public GlContext {
 public:
  EglContext() : egl_(eglApi()) {
    // Mesa reads EGL_PLATFORM when the display is opened; keep a user's own choice.
    setenv("EGL_PLATFORM", "surfaceless", /*overwrite=*/0);
    display_ = egl_.getDisplay(EGL_DEFAULT_DISPLAY);
    if (display_ == EGL_NO_DISPLAY) throw std::runtime_error(eglFailure(egl_, "eglGetDisplay"));
    EGLint major = 0, minor = 0;
    if (egl_.initialize(display_, &major, &minor) != EGL_TRUE)
      throw std::runtime_error(eglFailure(egl_, "eglInitialize"));
    const EGLint config_attributes[] = {
        EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
        EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8, EGL_COLOR_BUFFER_TYPE, EGL_RGB_BUFFER,
        EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config{};
    EGLint config_count = 0;
    if (egl_.chooseConfig(display_, config_attributes, &config, 1, &config_count) != EGL_TRUE ||
        config_count < 1) {
      fail("eglChooseConfig");
    }
    if (egl_.bindApi(EGL_OPENGL_API) != EGL_TRUE) fail("eglBindAPI");
    context_ = egl_.createContext(display_, config, EGL_NO_CONTEXT, nullptr);
    if (context_ == EGL_NO_CONTEXT) fail("eglCreateContext");
    makeCurrent();
  }
  ~EglContext() override {
    egl_.makeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) egl_.destroyContext(display_, context_);
    egl_.terminate(display_);
  }
  void makeCurrent() override {
    if (egl_.makeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE)
      throw std::runtime_error(eglFailure(egl_, "eglMakeCurrent"));
  }
  GlBackend backend() const override { return GlBackend::Egl; }

 private:
  [[noreturn]] void fail(const char* what) {
    std::string message = eglFailure(egl_, what);
    egl_.terminate(display_);
    throw std::runtime_error(message);
  }
  const EglApi& egl_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> createEglContext() { return std::make_unique<EglContext>(); }

}  // namespace mmmsim::render::detail
