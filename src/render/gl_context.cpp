#include "rcmsim/render/gl_context.hpp"

#include <GL/osmesa.h>

#include "rcmsim/render/render_error.hpp"

namespace rcmsim::render {

namespace {
// MuJoCo draws into its own framebuffer object; the default buffer only has to exist
constexpr int kDefaultBufferSize = 64;  // px
}  // namespace

struct GlContext::Impl {
  OSMesaContext ctx{nullptr};
  std::vector<unsigned char> buffer;  // RGBA, kDefaultBufferSize^2
};

GlContext::GlContext() : impl_(std::make_unique<Impl>()) {
  impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (impl_->ctx == nullptr) throw RenderError("OSMesaCreateContextExt failed (no OSMesa?)");
  impl_->buffer.assign(4 * kDefaultBufferSize * kDefaultBufferSize, 0);
  try {
    makeCurrent();
  } catch (...) {
    OSMesaDestroyContext(impl_->ctx);
    throw;
  }
}

GlContext::~GlContext() {
  if (impl_ && impl_->ctx) {
    if (OSMesaGetCurrentContext() == impl_->ctx) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(impl_->ctx);
  }
}

void GlContext::makeCurrent() {
  // re-binding the current context with the same buffer is a no-op
  if (OSMesaGetCurrentContext() == impl_->ctx) return;
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, kDefaultBufferSize,
                         kDefaultBufferSize)) {
    throw RenderError("OSMesaMakeCurrent failed");
  }
}

}  // namespace rcmsim::render
