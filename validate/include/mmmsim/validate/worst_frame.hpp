#pragma once
// A picture of the worst frame for the HTML report: the robot posed at the state of the worst
// violation (between frames too), the offending geoms in red (for a joint finding: the geoms of
// the bodies that joint moves), everything else pale; a front and a three-quarter view side by
// side, PNG-encoded. Needs the offscreen renderer (mmmsim_render) and an OpenGL context (a
// GLFW window under X/Xvfb, or EGL surfaceless): when either is missing it returns no picture
// and says why. Never affects the verdict.
#include <optional>
#include <string>

#include "mmmsim/validate/run_checks.hpp"

namespace mmmsim::validate {

struct WorstFramePicture {
  std::optional<std::string> png;  ///< PNG bytes, when rendering worked
  std::string caption;             ///< what is shown, or why there is no picture
};

/// The violation the picture shows: the deepest SELF_COLLISION, else the worst finding about a
/// joint; nullptr when there is none (a pass, or only timestamp / non-finite findings).
const Violation* violationToPicture(const CheckResult& result);

/// True when this build has the renderer (mmmsim_render was available at build time).
bool worstFrameRenderingBuilt();

/// Renders the picture; `width` × `height` per view.
WorstFramePicture renderWorstFrame(const CheckResult& result, const CheckInput& input, int width = 640, int height = 480);

}  // namespace mmmsim::validate
