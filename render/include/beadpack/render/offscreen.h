// An offscreen OpenGL 3.3+ core context with OSMesa (no display, no GPU: Mesa's llvmpipe).
// The only code that knows where the context comes from; see osmesa_context.cpp.
#pragma once

#include <memory>
#include <stdexcept>

#include "beadpack/render/gl_renderer.h"

namespace bp::render {

class OffscreenContext {
 public:
  /// Creates a core-profile context and makes it current on this thread. Throws GlError.
  /// llvmpipe is deterministic for a fixed LP_NUM_THREADS; if the variable is unset it is
  /// left to Mesa (the output does not depend on it in our tests; set it to pin it).
  OffscreenContext();
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Makes the context current on the calling thread.
  void makeCurrent();
  /// The GL function loader for GlRenderer.
  static GlLoader loader();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Convenience: one offscreen context plus a renderer, for `beadpack render` and tests.
class OffscreenRenderer {
 public:
  explicit OffscreenRenderer(const RendererDef& def = {});
  Image render(const Frame& frame) { return renderer_.render(frame); }
  GlRenderer& renderer() { return renderer_; }

 private:
  OffscreenContext context_;
  GlRenderer renderer_;
};

}  // namespace bp::render
