// One-off PNG snapshot of a simulation state.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "rcmsim/render/camera_spec.hpp"
#include "rcmsim/render/overlay_state.hpp"

namespace rcmsim::render {

class SceneDecor;

/// Renders state d of model m from camera into a width x height PNG at png_path, with the
/// overlay text when overlay is not null and the decorations when decor is not null. Creates
/// and destroys its own GL context (about 0.1 s); use VideoRecorder for many frames. Throws
/// RenderError on bad sizes, unknown cameras or an unwritable file.
void renderSnapshot(const mjModel* m, mjData* d, const CameraSpec& camera,
                    const OverlayState* overlay, int width, int height, const std::string& png_path,
                    const SceneDecor* decor = nullptr);

}  // namespace rcmsim::render
