// Draws a MuJoCo model's state, the scene decor, the overlay text and the live figure into a
// rectangle of whatever OpenGL context is current: the off-screen renderer and a window share it.
#pragma once

#include <mujoco/mujoco.h>

#include "rcmsim/render/camera_spec.hpp"
#include "rcmsim/render/overlay_state.hpp"

namespace rcmsim::render {

class SceneDecor;
class LiveErrorFigure;

/// What one frame shows: a main view, optionally split with a second view side by side.
///
/// Side by side keeps the output size: the frame is split into a left half (main camera) and a
/// right half (second camera), each (width/2) x height pixels.
struct FrameLayout {
  CameraSpec main;                                   ///< left (or only) view
  bool side_by_side{false};                          ///< split the frame in two views
  CameraSpec second{CameraSpec::named("incision")};  ///< right view when side_by_side
  bool overlay_text{true};                           ///< draw time, phase and errors
  bool live_plot{true};                              ///< draw the live error figure
};

/// Options of the abstract scene, fixed when a SceneDrawer is created.
struct DrawerOptions {
  bool shadows{false};      ///< render light shadows (about 2.5x slower with llvmpipe)
  bool reflections{false};  ///< render reflective floors
  int extra_geoms{0};       ///< scene geoms reserved beyond model geoms + SceneDecor::kMaxGeoms
};

/// The abstract scene of a model (mjvScene, mjvOption, the cameras) and how one frame is drawn
/// from it. It owns no OpenGL state: draw() renders through an mjrContext that the caller made
/// and made current (render::SceneRenderer's off-screen one, or a window's). Allocates nothing
/// per frame.
class SceneDrawer {
 public:
  /// Makes the scene for `m` (which must outlive the drawer); throws RenderError for a null
  /// model. Until setLayout(): MuJoCo's default free camera framing the whole model.
  SceneDrawer(const mjModel* m, const DrawerOptions& options = {});
  ~SceneDrawer();
  SceneDrawer(const SceneDrawer&) = delete;
  SceneDrawer& operator=(const SceneDrawer&) = delete;

  /// Checks and resolves the cameras of a layout once; throws RenderError on unknown names.
  void setLayout(const FrameLayout& layout);
  /// Draws state d into `viewport` of the current context `con`: the 3D view(s) with `decor`
  /// (may be null), the overlay text of `overlay` (may be null) and `figure` (may be null).
  void draw(mjData* d, const mjrRect& viewport, mjrContext* con, const SceneDecor* decor,
            const OverlayState* overlay, LiveErrorFigure* figure);

  /// The scene, its options and the main camera, for a window that moves the camera or picks
  /// bodies (mjv_moveCamera, mjv_select).
  mjvScene& scene() { return scn_; }
  mjvOption& option() { return opt_; }
  mjvPerturb& perturb() { return pert_; }
  mjvCamera& mainCamera() { return cam_main_; }
  /// Number of geoms in the scene after the last frame (model + decor).
  int lastGeomCount() const { return scn_.ngeom; }

 private:
  const mjModel* m_;
  mjvScene scn_{};
  mjvOption opt_{};
  mjvPerturb pert_{};
  FrameLayout layout_{};
  mjvCamera cam_main_{};
  mjvCamera cam_second_{};
  char labels_[128]{};
  char values_[256]{};
};

}  // namespace rcmsim::render
