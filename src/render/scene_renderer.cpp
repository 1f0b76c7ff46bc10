#include "rcmsim/render/scene_renderer.hpp"

#include <algorithm>
#include <cstdio>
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
  const mjModel* m{nullptr};
  std::unique_ptr<mjModel, ModelDeleter> gl_model;  // copy with a larger off-screen buffer
  mjvScene scn{};
  mjrContext con{};
  mjvOption opt{};
  mjvPerturb pert{};
  FrameLayout layout{};
  mjvCamera cam_main{};
  mjvCamera cam_second{};
  bool scene_made{false};
  bool context_made{false};
  char labels[128]{};
  char values[256]{};

  ~Impl() {
    // GL objects must be freed with their context current
    try {
      gl.makeCurrent();
    } catch (...) {
    }
    if (context_made) mjr_freeContext(&con);
    if (scene_made) mjv_freeScene(&scn);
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
  s.m = m;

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
  mjv_defaultScene(&s.scn);
  const int maxgeom =
      2 * (m->ngeom + m->nsite) + 500 + SceneDecor::kMaxGeoms + std::max(0, options.extra_geoms);
  mjv_makeScene(m, &s.scn, maxgeom);
  s.scene_made = true;
  s.scn.flags[mjRND_SHADOW] = options.shadows ? 1 : 0;
  s.scn.flags[mjRND_REFLECTION] = options.reflections ? 1 : 0;
  mjv_defaultOption(&s.opt);
  mjv_defaultPerturb(&s.pert);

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
  // until setLayout(): MuJoCo's default free camera framing the whole model
  s.layout.main.type = CameraSpec::Type::kFree;
  mjv_defaultFreeCamera(m, &s.cam_main);
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::setLayout(const FrameLayout& layout) {
  Impl& s = *impl_;
  FrameLayout checked = layout;
  checked.main.apply(s.m, &s.cam_main);
  if (checked.side_by_side) checked.second.apply(s.m, &s.cam_second);
  s.layout = checked;
}

void SceneRenderer::renderFrame(mjData* d, const SceneDecor* decor, const OverlayState* overlay,
                                LiveErrorFigure* figure, unsigned char* rgb_out) {
  Impl& s = *impl_;
  s.gl.makeCurrent();
  mjr_setBuffer(mjFB_OFFSCREEN, &s.con);
  const mjrRect full{0, 0, width_, height_};
  const int half = width_ / 2;
  const mjrRect left = s.layout.side_by_side ? mjrRect{0, 0, half, height_} : full;
  const mjrRect right{half, 0, width_ - half, height_};

  // 3D views
  mjv_updateScene(s.m, d, &s.opt, &s.pert, &s.cam_main, mjCAT_ALL, &s.scn);
  if (decor) decor->appendTo(&s.scn);
  mjr_render(left, &s.scn, &s.con);
  if (s.layout.side_by_side) {
    mjv_updateScene(s.m, d, &s.opt, &s.pert, &s.cam_second, mjCAT_ALL, &s.scn);
    if (decor) decor->appendTo(&s.scn);
    mjr_render(right, &s.scn, &s.con);
    const char* name = s.layout.second.type == CameraSpec::Type::kNamed
                           ? s.layout.second.name.c_str()
                           : "free camera";
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, right, name, nullptr, &s.con);
  }

  // text: time, phase, errors
  if (overlay && s.layout.overlay_text) {
    char rcm[32];
    char path[32];
    formatLengthUm(overlay->rcm_error_m, rcm, sizeof(rcm));
    formatLengthUm(overlay->path_error_m, path, sizeof(path));
    std::snprintf(s.labels, sizeof(s.labels), "time\nphase\nRCM error\npath error");
    std::snprintf(s.values, sizeof(s.values), "%.3f s\n%s\n%s\n%s", overlay->t_s,
                  overlay->phase ? overlay->phase : "", rcm, path);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, left, s.labels, s.values, &s.con);
  }

  // live plot in the top-right corner of the main view: the shipped cameras show the tool and
  // the tissue plate in the lower half
  if (figure && s.layout.live_plot) {
    const int fw = std::max(left.width * 2 / 5, 1);
    const int fh = std::max(left.height * 2 / 5, 1);
    figure->draw(mjrRect{left.left + left.width - fw, left.height - fh, fw, fh}, &s.con);
  }

  mjr_readPixels(rgb_out, nullptr, full, &s.con);
}

int SceneRenderer::lastGeomCount() const { return impl_->scn.ngeom; }

}  // namespace rcmsim::render
