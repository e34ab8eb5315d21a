// Draws a Frame with OpenGL 3.3 core. Assumes a current context from anywhere (OSMesa here,
// a GLFW window in the GUI); GL entry points come from the loader the caller passes
// (OSMesaGetProcAddress, glfwGetProcAddress), so this file never links a GL library.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "beadpack/render/frame.h"

namespace bp::render {

/// Returns the address of a GL function by name (nullptr if unknown).
using GlLoader = void* (*)(const char* name);

/// A GL failure (missing entry point, shader compile/link error, incomplete framebuffer).
struct GlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Renderer options.
struct RendererDef {
  int samples = 4;        ///< MSAA samples of the offscreen target (clamped to GL_MAX_SAMPLES)
  std::string fontPath;   ///< "" → findFontFile()
};

class GlRenderer {
 public:
  /// Needs a current GL ≥ 3.3 core context. Throws GlError / FontError.
  explicit GlRenderer(GlLoader loader, const RendererDef& def = {});
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  /// Draws into the currently bound framebuffer (e.g. a GLFW window's, 0), whose size is
  /// frame.width × frame.height pixels.
  void draw(const Frame& frame);

  /// Draws into an internal multisampled target and reads the pixels back.
  Image render(const Frame& frame);

  /// "OpenGL 4.5 (Core Profile) Mesa ... llvmpipe ..." for logs.
  std::string glInfo() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bp::render
