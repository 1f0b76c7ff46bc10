// A GLFW window with its OpenGL context and MuJoCo's mjrContext, owned in RAII style, and the
// input it receives handed to one listener. Private to rcmsim-view.
#pragma once

#include <mujoco/mujoco.h>

#include <stdexcept>
#include <string>

struct GLFWwindow;

namespace rcmsim::viewer {

/// There is no display to open a window on (DISPLAY unset, or no X server answers).
class NoDisplay : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a window's input is given to (GLFW's key, char, button, cursor and scroll events).
class InputListener {
 public:
  virtual ~InputListener() = default;
  virtual void onKey(int key, int action, int mods) = 0;
  virtual void onChar(unsigned codepoint) = 0;
  virtual void onButton(int button, int action, int mods, double x, double y) = 0;
  virtual void onCursor(double x, double y) = 0;
  virtual void onScroll(double dy) = 0;
};

/// One window (multisampled `samples` times per pixel, 0: none) with its context current on the creating thread and an
/// mjrContext for `m` (fonts at 100 %). Creating a second one at a time is not supported.
class GlfwWindow {
 public:
  /// Starts GLFW on the display; throws NoDisplay without one (DISPLAY unset, no X server).
  static void requireDisplay();
  /// Opens a width x height window titled `title`; throws NoDisplay without a display or
  /// without OpenGL on it.
  GlfwWindow(const mjModel* m, int width, int height, const std::string& title, int samples = 0);
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  /// Routes the input to `listener` (may be null).
  void setListener(InputListener* listener) { listener_ = listener; }
  /// The framebuffer rectangle (pixels).
  mjrRect viewport() const;
  /// The MuJoCo render context (bound to the window's framebuffer).
  mjrContext* context() { return &con_; }
  /// Shows the frame drawn.
  void swap();
  /// Handles pending events, waiting at most timeout_s for one (0: none).
  void poll(double timeout_s);
  /// True once the user asked to close the window (or requestClose()).
  bool closeRequested() const;
  void requestClose();
  /// s, GLFW's monotonic clock.
  static double now();
  /// The cursor's position (pixels from the top left).
  void cursor(double& x, double& y) const;
  /// True while `key` (GLFW key code) is held.
  bool keyDown(int key) const;

 private:
  static void keyCb(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void charCb(GLFWwindow* w, unsigned codepoint);
  static void buttonCb(GLFWwindow* w, int button, int action, int mods);
  static void cursorCb(GLFWwindow* w, double x, double y);
  static void scrollCb(GLFWwindow* w, double dx, double dy);

  GLFWwindow* window_{nullptr};
  mjrContext con_{};
  InputListener* listener_{nullptr};
};

}  // namespace rcmsim::viewer
