// The one place that creates a GL context: OSMesa, core profile, no display needed.
#include <GL/osmesa.h>

#include <vector>

#include "beadpack/render/offscreen.h"

namespace bp::render {

struct OffscreenContext::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer = std::vector<unsigned char>(16 * 16 * 4);  // default framebuffer (unused: we draw to FBOs)
};

OffscreenContext::OffscreenContext() : impl_(std::make_unique<Impl>()) {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx) throw GlError("OSMesa could not create an OpenGL 3.3 core context");
  makeCurrent();
}

OffscreenContext::~OffscreenContext() {
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

void OffscreenContext::makeCurrent() {
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, 16, 16))
    throw GlError("OSMesaMakeCurrent failed");
}

GlLoader OffscreenContext::loader() {
  return [](const char* name) -> void* { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); };
}

OffscreenRenderer::OffscreenRenderer(const RendererDef& def) : context_(), renderer_(OffscreenContext::loader(), def) {}

}  // namespace bp::render
