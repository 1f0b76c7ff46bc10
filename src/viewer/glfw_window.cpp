#include "glfw_window.hpp"

#include <GLFW/glfw3.h>

#include <cstdlib>

namespace rcmsim::viewer {
namespace {

// GLFW reports its errors here; the constructor turns a failed start into one message
std::string g_last_error;
void errorCb(int /*code*/, const char* text) { g_last_error = text ? text : ""; }

GlfwWindow* self(GLFWwindow* w) { return static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w)); }

}  // namespace

void GlfwWindow::requireDisplay() {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0')) {
    throw NoDisplay("no display: set DISPLAY, or use rcmsim run --video");
  }
  glfwSetErrorCallback(errorCb);
  if (glfwInit() != GLFW_TRUE) {
    throw NoDisplay("no display: set DISPLAY, or use rcmsim run --video (" + g_last_error + ")");
  }
}

GlfwWindow::GlfwWindow(const mjModel* m, int width, int height, const std::string& title, int samples) {
  requireDisplay();
  glfwWindowHint(GLFW_SAMPLES, samples);
  glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    const std::string why = g_last_error;
    glfwTerminate();
    throw NoDisplay("no OpenGL window on this display (" + why + "): use rcmsim run --video");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(0);  // pacing is the frame loop's, not the display's
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, keyCb);
  glfwSetCharCallback(window_, charCb);
  glfwSetMouseButtonCallback(window_, buttonCb);
  glfwSetCursorPosCallback(window_, cursorCb);
  glfwSetScrollCallback(window_, scrollCb);
  mjr_defaultContext(&con_);
  mjr_makeContext(m, &con_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_WINDOW, &con_);
}

GlfwWindow::~GlfwWindow() {
  mjr_freeContext(&con_);
  if (window_ != nullptr) glfwDestroyWindow(window_);
  glfwTerminate();
}

mjrRect GlfwWindow::viewport() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return mjrRect{0, 0, w, h};
}

void GlfwWindow::swap() { glfwSwapBuffers(window_); }

void GlfwWindow::poll(double timeout_s) {
  if (timeout_s > 0.0) {
    glfwWaitEventsTimeout(timeout_s);
  } else {
    glfwPollEvents();
  }
}

bool GlfwWindow::closeRequested() const { return glfwWindowShouldClose(window_) != 0; }
void GlfwWindow::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
double GlfwWindow::now() { return glfwGetTime(); }
void GlfwWindow::cursor(double& x, double& y) const { glfwGetCursorPos(window_, &x, &y); }
bool GlfwWindow::keyDown(int key) const { return glfwGetKey(window_, key) == GLFW_PRESS; }

void GlfwWindow::keyCb(GLFWwindow* w, int key, int /*scancode*/, int action, int mods) {
  if (auto* s = self(w); s && s->listener_) s->listener_->onKey(key, action, mods);
}
void GlfwWindow::charCb(GLFWwindow* w, unsigned codepoint) {
  if (auto* s = self(w); s && s->listener_) s->listener_->onChar(codepoint);
}
void GlfwWindow::buttonCb(GLFWwindow* w, int button, int action, int mods) {
  if (auto* s = self(w); s && s->listener_) {
    double x = 0, y = 0;
    glfwGetCursorPos(w, &x, &y);
    s->listener_->onButton(button, action, mods, x, y);
  }
}
void GlfwWindow::cursorCb(GLFWwindow* w, double x, double y) {
  if (auto* s = self(w); s && s->listener_) s->listener_->onCursor(x, y);
}
void GlfwWindow::scrollCb(GLFWwindow* w, double /*dx*/, double dy) {
  if (auto* s = self(w); s && s->listener_) s->listener_->onScroll(dy);
}

}  // namespace rcmsim::viewer
