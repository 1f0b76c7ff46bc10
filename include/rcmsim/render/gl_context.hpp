// Off-screen OpenGL context (OSMesa, software rendering) owned in RAII style.
#pragma once

#include <memory>
#include <vector>

namespace rcmsim::render {

/// An OSMesa RGBA context (24-bit depth, 8-bit stencil) with a small default framebuffer.
///
/// MuJoCo renders into its own off-screen framebuffer object (mjFB_OFFSCREEN), so the OSMesa
/// buffer only has to exist. OpenGL contexts are current per thread: call makeCurrent() on the
/// thread that renders, before every batch of GL calls (several contexts may coexist).
class GlContext {
 public:
  /// Creates the context; throws RenderError when OSMesa cannot create or bind it.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Binds this context to the calling thread; throws RenderError on failure.
  void makeCurrent();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rcmsim::render
