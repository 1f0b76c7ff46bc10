#include "rcmsim/render/scene_renderer.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <sstream>

#include "rcmsim/render/gl_context.hpp"
#include "rcmsim/render/live_figure.hpp"
#include "rcmsim/render/render_error.hpp"
#include "rcmsim/render/scene_decor.hpp"

namespace rcmsim::render {

namespace {

constexpr int kMaxFrameSize = 8192;  // px, per side
constexpr int kMaxSamples = 16;      // off-screen multisamples

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};

int fontScaleFor(int height) {
  if (height < 300) return mjFONTSCALE_50;
  if (height < 900) return mjFONTSCALE_100;
  return mjFONTSCALE_150;
}

}  // namespace

struct SceneRenderer::Impl {
  GlContext gl;
  std::unique_ptr<mjModel, ModelDeleter> gl_model;  // copy with a larger off-screen buffer
  std::optional<SceneDrawer> drawer;
  mjrContext con{};
  bool context_made{false};

  ~Impl() {
    // GL objects must be freed with their context current
    try {
      gl.makeCurrent();
    } catch (...) {
    }
    if (context_made) mjr_freeContext(&con);
  }
};

SceneRenderer::SceneRenderer(const mjModel* m, int width, int height,
                             const RendererOptions& options)
    : width_(width), height_(height) {
  if (m == nullptr) throw RenderError("SceneRenderer: model is null");
  if (width <= 0 || height <= 0 || width > kMaxFrameSize || height > kMaxFrameSize) {
    std::ostringstream msg;
    msg << "render size: " << width << "x" << height << " must be in [1, " << kMaxFrameSize
        << "] px per side";
    throw RenderError(msg.str());
  }
  if (options.multisamples < -1 || options.multisamples > kMaxSamples) {
    std::ostringstream msg;
    msg << "render multisamples: " << options.multisamples << " must be -1 (model) or in [0, "
        << kMaxSamples << "]";
    throw RenderError(msg.str());
  }
  impl_ = std::make_unique<Impl>();
  Impl& s = *impl_;

  // the off-screen buffer (size, multisampling) comes from the model; a private copy changes it
  // when the frame does not fit or other multisampling is asked for
  const mjModel* gl_model = m;
  const int samples = options.multisamples < 0 ? m->vis.quality.offsamples : options.multisamples;
  if (m->vis.global.offwidth < width || m->vis.global.offheight < height ||
      samples != m->vis.quality.offsamples) {
    s.gl_model.reset(mj_copyModel(nullptr, m));
    if (!s.gl_model) throw RenderError("SceneRenderer: mj_copyModel failed");
    s.gl_model->vis.global.offwidth = std::max(width, m->vis.global.offwidth);
    s.gl_model->vis.global.offheight = std::max(height, m->vis.global.offheight);
    s.gl_model->vis.quality.offsamples = samples;
    gl_model = s.gl_model.get();
  }

  // abstract scene: model geoms plus room for the decorations
  DrawerOptions drawer_options;
  drawer_options.shadows = options.shadows;
  drawer_options.reflections = options.reflections;
  drawer_options.extra_geoms = options.extra_geoms;
  s.drawer.emplace(m, drawer_options);

  // GL context on the off-screen framebuffer
  mjr_defaultContext(&s.con);
  mjr_makeContext(gl_model, &s.con, fontScaleFor(height));
  s.context_made = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &s.con);
  if (s.con.currentBuffer != mjFB_OFFSCREEN) {
    throw RenderError("SceneRenderer: off-screen framebuffer not available");
  }
  if (s.con.offWidth < width || s.con.offHeight < height) {
    std::ostringstream msg;
    msg << "SceneRenderer: off-screen buffer " << s.con.offWidth << "x" << s.con.offHeight
        << " smaller than " << width << "x" << height;
    throw RenderError(msg.str());
  }
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::setLayout(const FrameLayout& layout) { impl_->drawer->setLayout(layout); }

void SceneRenderer::renderFrame(mjData* d, const SceneDecor* decor, const OverlayState* overlay,
                                LiveErrorFigure* figure, unsigned char* rgb_out) {
  Impl& s = *impl_;
  s.gl.makeCurrent();
  mjr_setBuffer(mjFB_OFFSCREEN, &s.con);
  const mjrRect full{0, 0, width_, height_};
  s.drawer->draw(d, full, &s.con, decor, overlay, figure);
  mjr_readPixels(rgb_out, nullptr, full, &s.con);
}

int SceneRenderer::lastGeomCount() const { return impl_->drawer->lastGeomCount(); }

SceneDrawer& SceneRenderer::drawer() { return *impl_->drawer; }

}  // namespace rcmsim::render
