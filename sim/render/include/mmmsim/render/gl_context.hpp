#pragma once
// An OpenGL context for MuJoCo's renderer (mjr_*), headless or in a window.
//
// Two back ends, selectable at run time:
//  - GLFW: a hidden (or, for the viewer, visible) GLFW window on an X server; headless machines run
//    the program under `xvfb-run -a -s "-screen 0 1280x1024x24"`.
//  - EGL surfaceless: no X server at all. libEGL is loaded with dlopen only when this back end is
//    chosen (so a GLFW program never has EGL's loader in its global symbol table, see
//    reference/tracker_and_mujoco.md B.2), and the Mesa surfaceless platform is used
//    (EGL_PLATFORM=surfaceless unless the user set EGL_PLATFORM).
// `Auto` picks GLFW when DISPLAY is set and EGL otherwise; the environment variable MMMSIM_GL
// (`glfw` or `egl`) overrides `Auto`.
#include <memory>
#include <string>
#include <string_view>

struct GLFWwindow;

namespace mmmsim::render {

enum class GlBackend { Auto, Glfw, Egl };

/// "auto", "glfw", "egl" (case-sensitive); throws UsageError for anything else.
GlBackend parseGlBackend(std::string_view text);
std::string_view toString(GlBackend backend);
/// What `Auto` resolves to in this process (MMMSIM_GL, then DISPLAY).
GlBackend resolveGlBackend(GlBackend requested);

struct GlWindowOptions {
  bool visible = false;       ///< only GLFW: show the window (the viewer); EGL ignores it
  int width = 64;             ///< window size in screen pixels (offscreen rendering has its own size)
  int height = 64;
  std::string title = "mmmsim";
};

/// Owns a context and makes it current on construction. Not thread-safe; one per thread.
class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Creates and makes current a context of the requested back end. Throws std::runtime_error
  /// with the back end's own error message when it cannot (no X server for GLFW, no EGL display).
  static std::unique_ptr<GlContext> create(GlBackend backend = GlBackend::Auto,
                                           const GlWindowOptions& options = {});

  virtual void makeCurrent() = 0;
  virtual GlBackend backend() const = 0;
  /// The GLFW window (nullptr for EGL).
  virtual GLFWwindow* window() { return nullptr; }

 protected:
  GlContext() = default;
};

}  // namespace mmmsim::render
