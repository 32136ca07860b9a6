// Back-end selection for GlContext; the back ends are in glfw_context.cpp and egl_context.cpp.
#include "mmmsim/render/gl_context.hpp"

#include <cstdlib>

#include "gl_backends.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim::render {

GlBackend parseGlBackend(std::string_view text) {
  if (text == "auto") return GlBackend::Auto;
  if (text == "glfw") return GlBackend::Glfw;
  if (text == "egl") return GlBackend::Egl;
  throw UsageError("unknown GL back end '" + std::string(text) + "' (expected auto, glfw or egl)");
}

std::string_view toString(GlBackend backend) {
  switch (backend) {
    case GlBackend::Glfw: return "glfw";
    case GlBackend::Egl: return "egl";
    case GlBackend::Auto: break;
  }
  return "auto";
}

GlBackend resolveGlBackend(GlBackend requested) {
  if (requested != GlBackend::Auto) return requested;
  if (const char* env = std::getenv("MMMSIM_GL"); env && *env) {
    GlBackend from_env = parseGlBackend(env);
    if (from_env != GlBackend::Auto) return from_env;
  }
  const char* display = std::getenv("DISPLAY");
  return (display && *display) ? GlBackend::Glfw : GlBackend::Egl;
}

std::unique_ptr<GlContext> GlContext::create(GlBackend backend, const GlWindowOptions& options) {
  if (resolveGlBackend(backend) == GlBackend::Glfw) return detail::createGlfwContext(options);
  return detail::createEglContext();
}

}  // namespace mmmsim::render
