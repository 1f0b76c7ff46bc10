// Off-screen renderer of a MuJoCo model: the OSMesa context and mjrContext in one RAII owner,
// drawing through a SceneDrawer.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>

#include "rcmsim/render/camera_spec.hpp"
#include "rcmsim/render/overlay_state.hpp"
#include "rcmsim/render/scene_drawer.hpp"

namespace rcmsim::render {

class SceneDecor;
class LiveErrorFigure;

/// Options fixed when a SceneRenderer is created.
struct RendererOptions {
  bool shadows{false};      ///< render light shadows (about 2.5x slower with llvmpipe)
  bool reflections{false};  ///< render reflective floors
  int extra_geoms{0};       ///< scene geoms reserved beyond model geoms + SceneDecor::kMaxGeoms
  /// off-screen multisampling (anti-aliasing) samples per pixel; -1 keeps the model's
  /// <visual><quality offsamples>. With llvmpipe 4 samples cost about 2.5x the CPU of 0.
  int multisamples{-1};
};

/// Renders frames of a model off-screen with OSMesa (software OpenGL) through MuJoCo's
/// mjr_* renderer, reading them back as packed RGB bytes, bottom row first (OpenGL order).
///
/// Preconditions: the model outlives the renderer; every call comes from one thread.
/// When the model's <visual><global offwidth/offheight> is smaller than the requested size, or
/// options.multisamples differs from the model's offsamples, a private copy of the model with
/// that off-screen buffer is used for the GL context (the caller's model and data are still used
/// for the scene). Rendering never changes the
/// physics: mjv_updateScene reads mjData and only uses its scratch stack, which is restored.
class SceneRenderer {
 public:
  /// Creates the GL context and scene for frames of width x height pixels (> 0); throws
  /// RenderError on bad sizes or when OpenGL cannot be set up.
  SceneRenderer(const mjModel* m, int width, int height, const RendererOptions& options = {});
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Frame width in pixels.
  int width() const { return width_; }
  /// Frame height in pixels.
  int height() const { return height_; }

  /// Checks and resolves the cameras of a layout once; throws RenderError on unknown names.
  void setLayout(const FrameLayout& layout);

  /// Renders one frame of state d with the current layout, adding decor (may be null), the
  /// overlay text and the live figure (may be null), and reads it into rgb_out, which must
  /// hold width*height*3 bytes (rows bottom-up). Allocates nothing.
  void renderFrame(mjData* d, const SceneDecor* decor, const OverlayState* overlay,
                   LiveErrorFigure* figure, unsigned char* rgb_out);

  /// Number of geoms in the scene after the last frame (model + decor).
  int lastGeomCount() const;
  /// The drawer it renders with (the abstract scene and cameras).
  SceneDrawer& drawer();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_;
  int height_;
};

}  // namespace rcmsim::render
