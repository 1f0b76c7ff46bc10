#include "rcmsim/render/gl_context.hpp"

#include <GL/osmesa.h>
#include <dlfcn.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <mutex>
#include <string>

#include "rcmsim/render/render_error.hpp"

namespace rcmsim::render {

namespace {
// MuJoCo draws into its own framebuffer object; the default buffer only has to exist
constexpr int kDefaultBufferSize = 64;  // px

// OSMesa is loaded on first use, not linked: it pulls in LLVM (about 30 MB resident), which a
// headless run without video must not pay for. MuJoCo itself finds GL through
// OSMesaGetProcAddress in the library loaded here (RTLD_GLOBAL).
struct OsMesaApi {
  OSMesaContext (*createContextExt)(GLenum, GLint, GLint, GLint, OSMesaContext){nullptr};
  GLboolean (*makeCurrent)(OSMesaContext, void*, GLenum, GLsizei, GLsizei){nullptr};
  void (*destroyContext)(OSMesaContext){nullptr};
  OSMesaContext (*getCurrentContext)(){nullptr};
  std::string error;
};

template <typename F>
void bind(void* lib, const char* name, F& fn, std::string& error) {
  fn = reinterpret_cast<F>(dlsym(lib, name));
  if (!fn && error.empty()) error = std::string("libOSMesa has no symbol ") + name;
}

const OsMesaApi& osmesa() {
  static OsMesaApi api;
  static std::once_flag once;
  std::call_once(once, [] {
#if defined(__GLIBC__)
    // llvmpipe mallocs and frees a few MB per frame. glibc's adaptive thresholds (set by the
    // largest block freed so far) then either mmap/munmap those blocks or trim the heap after
    // every frame, and each frame pays fresh zeroed pages: a default run with video took 13 s
    // instead of 9 s, 1.5 s of it in the kernel, once the process stopped freeing a 10 MB block
    // early on. Fixed thresholds keep the blocks in the heap (rendering processes only).
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
    void* lib = nullptr;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
      lib = dlopen(name, RTLD_NOW | RTLD_GLOBAL);
      if (lib) break;
    }
    if (!lib) {
      api.error = "cannot load libOSMesa.so.8 (install the Debian package libosmesa6)";
      return;
    }
    bind(lib, "OSMesaCreateContextExt", api.createContextExt, api.error);
    bind(lib, "OSMesaMakeCurrent", api.makeCurrent, api.error);
    bind(lib, "OSMesaDestroyContext", api.destroyContext, api.error);
    bind(lib, "OSMesaGetCurrentContext", api.getCurrentContext, api.error);
  });
  if (!api.error.empty()) throw RenderError(api.error);
  return api;
}

}  // namespace

struct GlContext::Impl {
  OSMesaContext ctx{nullptr};
  std::vector<unsigned char> buffer;  // RGBA, kDefaultBufferSize^2
};

GlContext::GlContext() : impl_(std::make_unique<Impl>()) {
  impl_->ctx = osmesa().createContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (impl_->ctx == nullptr) throw RenderError("OSMesaCreateContextExt failed (no OSMesa?)");
  impl_->buffer.assign(4 * kDefaultBufferSize * kDefaultBufferSize, 0);
  try {
    makeCurrent();
  } catch (...) {
    osmesa().destroyContext(impl_->ctx);
    throw;
  }
}

GlContext::~GlContext() {
  if (impl_ && impl_->ctx) {
    const OsMesaApi& api = osmesa();
    if (api.getCurrentContext() == impl_->ctx) api.makeCurrent(nullptr, nullptr, 0, 0, 0);
    api.destroyContext(impl_->ctx);
  }
}

void GlContext::makeCurrent() {
  // re-binding the current context with the same buffer is a no-op
  const OsMesaApi& api = osmesa();
  if (api.getCurrentContext() == impl_->ctx) return;
  if (!api.makeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, kDefaultBufferSize,
                         kDefaultBufferSize)) {
    throw RenderError("OSMesaMakeCurrent failed");
  }
}

}  // namespace rcmsim::render
