#include "rcmsim/render/scene_drawer.hpp"

#include <algorithm>
#include <cstdio>

#include "rcmsim/render/live_figure.hpp"
#include "rcmsim/render/render_error.hpp"
#include "rcmsim/render/scene_decor.hpp"

namespace rcmsim::render {

SceneDrawer::SceneDrawer(const mjModel* m, const DrawerOptions& options) : m_(m) {
  if (m == nullptr) throw RenderError("SceneDrawer: model is null");
  // abstract scene: model geoms plus room for the decorations
  mjv_defaultScene(&scn_);
  const int maxgeom =
      2 * (m->ngeom + m->nsite) + 500 + SceneDecor::kMaxGeoms + std::max(0, options.extra_geoms);
  mjv_makeScene(m, &scn_, maxgeom);
  scn_.flags[mjRND_SHADOW] = options.shadows ? 1 : 0;
  scn_.flags[mjRND_REFLECTION] = options.reflections ? 1 : 0;
  mjv_defaultOption(&opt_);
  mjv_defaultPerturb(&pert_);
  layout_.main.type = CameraSpec::Type::kFree;
  mjv_defaultFreeCamera(m, &cam_main_);
}

SceneDrawer::~SceneDrawer() { mjv_freeScene(&scn_); }

void SceneDrawer::setLayout(const FrameLayout& layout) {
  FrameLayout checked = layout;
  checked.main.apply(m_, &cam_main_);
  if (checked.side_by_side) checked.second.apply(m_, &cam_second_);
  layout_ = checked;
}

void SceneDrawer::draw(mjData* d, const mjrRect& viewport, mjrContext* con,
                       const SceneDecor* decor, const OverlayState* overlay,
                       LiveErrorFigure* figure) {
  const int half = viewport.width / 2;
  const mjrRect left = layout_.side_by_side
                           ? mjrRect{viewport.left, viewport.bottom, half, viewport.height}
                           : viewport;
  const mjrRect right{viewport.left + half, viewport.bottom, viewport.width - half,
                      viewport.height};

  // 3D views
  mjv_updateScene(m_, d, &opt_, &pert_, &cam_main_, mjCAT_ALL, &scn_);
  if (decor) decor->appendTo(&scn_);
  mjr_render(left, &scn_, con);
  if (layout_.side_by_side) {
    mjv_updateScene(m_, d, &opt_, &pert_, &cam_second_, mjCAT_ALL, &scn_);
    if (decor) decor->appendTo(&scn_);
    mjr_render(right, &scn_, con);
    const char* name = layout_.second.type == CameraSpec::Type::kNamed
                           ? layout_.second.name.c_str()
                           : "free camera";
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, right, name, nullptr, con);
  }

  // text: time, phase, errors
  if (overlay && layout_.overlay_text) {
    char rcm[32];
    char path[32];
    formatLengthUm(overlay->rcm_error_m, rcm, sizeof(rcm));
    formatLengthUm(overlay->path_error_m, path, sizeof(path));
    if (overlay->has_clearance) {
      std::snprintf(labels_, sizeof(labels_), "time\nphase\nRCM error\npath error\nclearance");
      std::snprintf(values_, sizeof(values_), "%.3f s\n%s\n%s\n%s\n%.1f mm", overlay->t_s,
                    overlay->phase ? overlay->phase : "", rcm, path, 1e3 * overlay->clearance_m);
    } else {
      std::snprintf(labels_, sizeof(labels_), "time\nphase\nRCM error\npath error");
      std::snprintf(values_, sizeof(values_), "%.3f s\n%s\n%s\n%s", overlay->t_s,
                    overlay->phase ? overlay->phase : "", rcm, path);
    }
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, left, labels_, values_, con);
  }

  // live plot in the top-right corner of the main view: the shipped cameras show the tool and
  // the tissue plate in the lower half
  if (figure && layout_.live_plot) {
    const int fw = std::max(left.width * 2 / 5, 1);
    const int fh = std::max(left.height * 2 / 5, 1);
    figure->draw(mjrRect{left.left + left.width - fw, left.bottom + left.height - fh, fw, fh}, con);
  }
}

}  // namespace rcmsim::render
