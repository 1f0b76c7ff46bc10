// The viewer's window loop: a ViewSource drawn into a GLFW window through render::SceneDrawer,
// with the keys, the mouse, the HUD, the live figure and screenshots. Private to rcmsim-view.
#pragma once

#include <string>
#include <vector>

#include "glfw_window.hpp"
#include "rcmsim/render/scene_drawer.hpp"
#include "rcmsim/sim/mujoco_ptr.hpp"
#include "view_source.hpp"

namespace rcmsim::viewer {

/// One window on one source. run() returns the exit status (the source's, on close).
class ViewerApp final : public InputListener {
 public:
  /// Opens the window; throws NoDisplay without a display.
  ViewerApp(ViewSource& source, const ViewOptions& options);
  /// Runs the frame loop until the window closes (or the run ends, with --close-at-end, or a
  /// SIGINT / SIGTERM), then prints the frame statistics.
  int run();

  void onKey(int key, int action, int mods) override;
  void onChar(unsigned codepoint) override;
  void onButton(int button, int action, int mods, double x, double y) override;
  void onCursor(double x, double y) override;
  void onScroll(double dy) override;

 private:
  template <typename F>
  void guarded(F&& f);
  void key(int key, int action, int mods);
  void character(unsigned codepoint);
  void button(int button, int action, int mods, double x, double y);
  void cursor(double x, double y);
  void scroll(double dy);
  void draw();
  void screenshot();
  void cycleCamera();
  void selectAt(double x, double y);
  void seekBar(double x);
  void freeCameraFromCurrent();
  mjrRect barRect(const mjrRect& vp) const;

  ViewSource& src_;
  ViewOptions o_;
  // the window's copy of the world model: the same bodies (it draws the source's mjData), with
  // its site frames drawn small enough to see the scene through them
  sim::MjModelPtr model_;
  GlfwWindow window_;
  render::SceneDrawer drawer_;
  std::vector<unsigned char> rgb_;
  int camera_{-2};  // -1 free, >= 0 a model camera, -2 the scenario's (output.camera)
  bool help_{false};
  bool forces_{false};
  bool site_frames_{false};
  bool screenshot_due_{false};
  bool dirty_{true};  // input since the last frame
  // the mouse
  bool left_{false}, right_{false}, middle_{false};
  bool pushing_{false}, bar_drag_{false};
  double last_x_{0.0}, last_y_{0.0};
  double click_t_{-1.0}, click_x_{0.0}, click_y_{0.0};
  // frame statistics
  long long frames_{0};
  double wall0_{0.0}, sim0_{0.0}, last_draw_{-1.0};
  char labels_[512]{};
  char values_[1024]{};
};

}  // namespace rcmsim::viewer
