#include "rcmsim/render/snapshot.hpp"

#include <vector>

#include "rcmsim/render/png_writer.hpp"
#include "rcmsim/render/scene_renderer.hpp"

namespace rcmsim::render {

void renderSnapshot(const mjModel* m, mjData* d, const CameraSpec& camera,
                    const OverlayState* overlay, int width, int height, const std::string& png_path,
                    const SceneDecor* decor) {
  camera.validateAgainst(m, "snapshot.camera");
  SceneRenderer renderer(m, width, height);
  FrameLayout layout;
  layout.main = camera;
  layout.live_plot = false;
  renderer.setLayout(layout);
  std::vector<unsigned char> rgb(static_cast<std::size_t>(width) * height * 3);
  renderer.renderFrame(d, decor, overlay, nullptr, rgb.data());
  writePngRgb(png_path, rgb.data(), width, height, true);
}

}  // namespace rcmsim::render
