#pragma once
// Internal: the two GlContext back ends.
#include <memory>

#include "mmmsim/render/gl_context.hpp"

namespace mmmsim::render::detail {
std::unique_ptr<GlContext> createGlfwContext(const GlWindowOptions& options);
std::unique_ptr<GlContext> createEglContext();
}  // namespace mmmsim::render::detail
