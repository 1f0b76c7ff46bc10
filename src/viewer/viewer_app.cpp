#include "viewer_app.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "rcmsim/app/interrupt.hpp"
#include "rcmsim/app/video_observer.hpp"
#include "rcmsim/render/png_writer.hpp"
#include "wall_clock.hpp"

namespace rcmsim::viewer {
namespace {

constexpr double kMaxFps = 60.0;          // frames drawn per second at most
constexpr double kIdleRedrawS = 0.5;      // s between frames while paused and untouched
constexpr double kDoubleClickS = 0.35;    // s between the clicks of a double-click
constexpr int kBarHeight = 22;            // px, the replay's time bar

sim::MjModelPtr displayModel(const mjModel* m) {
  sim::MjModelPtr copy(mj_copyModel(nullptr, m));
  if (!copy) throw std::runtime_error("cannot copy the world model for the window");
  copy->vis.scale.framelength *= 0.25f;  // MuJoCo's default frames span the tool and the plate
  copy->vis.scale.framewidth *= 0.4f;
  return copy;
}

render::FrameLayout layoutFor(const ViewSource& s, const ViewOptions& o) {
  render::FrameLayout l;
  l.main = app::videoConfigFor(s.scenario()).camera;
  l.side_by_side = false;
  l.overlay_text = o.video_frame;  // the video's text; otherwise the HUD is drawn instead
  l.live_plot = !o.video_frame;
  return l;
}

}  // namespace

ViewerApp::ViewerApp(ViewSource& source, const ViewOptions& o)
    : src_(source),
      o_(o),
      model_(displayModel(source.model())),
      window_(model_.get(), o.width, o.height,
              std::string("rcmsim view: ") + source.scenario().name + (source.replay() ? " (replay)" : ""),
              // llvmpipe draws 1280x720 at about 35 frames/s without multisampling, 16 with 4x;
              // the frame `render --at` draws is the video's, multisampled as its model says
              o.video_frame ? source.model()->vis.quality.offsamples : 0),
      drawer_(model_.get()) {
  drawer_.setLayout(layoutFor(source, o));
  window_.setListener(this);
}

int ViewerApp::run() {
  wall0_ = wallNow();
  sim0_ = src_.time();
  src_.start(wall0_);
  bool interrupted = false;
  while (!window_.closeRequested()) {
    if (app::interrupted()) {
      interrupted = true;
      break;
    }
    const double now = wallNow();
    src_.tick(now);
    // paused (or ended) and untouched, nothing on the screen changes: a frame now and then
    // (a resized or uncovered window) instead of 60 a second
    const bool idle = (src_.paused() || src_.ended()) && !dirty_;
    const double interval = idle ? kIdleRedrawS : 1.0 / kMaxFps;
    if (last_draw_ < 0.0 || now - last_draw_ >= interval || screenshot_due_) {
      draw();
      last_draw_ = now;
      dirty_ = false;
    }
    if (o_.close_at_end && src_.ended()) break;
    // wait for input until the next frame is due: the steps due meanwhile run then, all of
    // them (the pacer counts them from the clock)
    window_.poll(std::max(last_draw_ + interval - wallNow(), 1e-4));
  }
  // the run's own time: until its last step (the outputs written after it are not the view's)
  const double wall = (std::isfinite(src_.endWall()) ? src_.endWall() : wallNow()) - wall0_;
  const double simulated = src_.time() - sim0_;
  std::printf("view: drew %lld frames in %.2f s (%.1f frames/s); %s %.3f s (%.2fx real time)\n", frames_, wall,
              wall > 0 ? static_cast<double>(frames_) / wall : 0.0, src_.replay() ? "replayed" : "simulated",
              simulated, wall > 0 ? simulated / wall : 0.0);
  std::fflush(stdout);
  return src_.close(interrupted);
}

void ViewerApp::draw() {
  const mjrRect vp = window_.viewport();
  if (vp.width <= 0 || vp.height <= 0) return;
  mjrContext* con = window_.context();
  mjData* d = src_.data();
  drawer_.option().flags[mjVIS_CONTACTFORCE] = forces_ ? 1 : 0;
  drawer_.option().flags[mjVIS_CONTACTPOINT] = forces_ ? 1 : 0;
  drawer_.option().flags[mjVIS_PERTFORCE] = 1;
  const bool bar = src_.replay() && !o_.video_frame;
  mjrRect view = vp;
  if (bar) {
    view.bottom += kBarHeight;
    view.height -= kBarHeight;
  }
  if (o_.video_frame) {
    const render::OverlayState ov = src_.overlay();
    drawer_.draw(d, view, con, &src_.decor(), &ov, nullptr);
  } else {
    drawer_.draw(d, view, con, &src_.decor(), nullptr, &src_.figure());
    HudValues h;
    src_.hud(h);
    if (drawer_.perturb().select > 0) h.selected = mj_id2name(model_.get(), mjOBJ_BODY, drawer_.perturb().select);
    if (h.selected == nullptr) h.selected = "";
    formatHud(h, labels_, sizeof labels_, values_, sizeof values_);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, view, labels_, values_, con);
    if (help_) {
      mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMRIGHT, view, helpLabels(src_.replay()), helpValues(src_.replay()), con);
    } else {
      mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMRIGHT, view, "h", "help", con);
    }
    if (bar) {
      const mjrRect r = barRect(vp);
      mjr_rectangle(r, 0.15f, 0.15f, 0.15f, 1.0f);
      const int fill = static_cast<int>(std::lround(src_.fraction() * r.width));
      mjr_rectangle(mjrRect{r.left, r.bottom, std::max(fill, 1), r.height}, 0.2f, 0.55f, 0.95f, 1.0f);
      char t[64];
      std::snprintf(t, sizeof t, "%.3f s", src_.time());
      mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, r, t, nullptr, con);
    }
  }
  if (screenshot_due_) {
    screenshot_due_ = false;
    screenshot();
  }
  window_.swap();
  ++frames_;
}

// the input callbacks are called from GLFW's C code: nothing may leave them as an exception
template <typename F>
void ViewerApp::guarded(F&& f) {
  dirty_ = true;  // input: the next frame shows its effect
  try {
    f();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rcmsim: error: %s\n", e.what());
  }
  std::fflush(stdout);
}

void ViewerApp::onKey(int key_code, int action, int mods) { guarded([&] { key(key_code, action, mods); }); }
void ViewerApp::onChar(unsigned c) { guarded([&] { character(c); }); }
void ViewerApp::onButton(int b, int action, int mods, double x, double y) {
  guarded([&] { button(b, action, mods, x, y); });
}
void ViewerApp::onCursor(double x, double y) { guarded([&] { cursor(x, y); }); }
void ViewerApp::onScroll(double dy) { guarded([&] { scroll(dy); }); }

mjrRect ViewerApp::barRect(const mjrRect& vp) const { return mjrRect{vp.left, vp.bottom, vp.width, kBarHeight}; }

void ViewerApp::screenshot() {
  const mjrRect vp = window_.viewport();
  rgb_.resize(static_cast<std::size_t>(vp.width) * static_cast<std::size_t>(vp.height) * 3);
  mjr_readPixels(rgb_.data(), nullptr, vp, window_.context());
  // never over a file: the same instant shot twice gets _2, _3, ...
  std::filesystem::path path;
  std::error_code ec;
  for (int n = 1; n < 1000; ++n) {
    char name[96];
    std::snprintf(name, sizeof name, "%s_t%09.4fs%s.png", src_.replay() ? "replay" : "screenshot", src_.time(),
                  n == 1 ? "" : ("_" + std::to_string(n)).c_str());
    path = std::filesystem::path(src_.outputDir()) / name;
    if (!std::filesystem::exists(path, ec)) break;
  }
  try {
    std::filesystem::create_directories(src_.outputDir(), ec);
    render::writePngRgb(path.string(), rgb_.data(), vp.width, vp.height, true);
    std::printf("view: screenshot %s (t = %.4f s)\n", path.string().c_str(), src_.time());
  } catch (const std::exception& e) {
    std::printf("view: screenshot failed: %s\n", e.what());
  }
  std::fflush(stdout);
}

void ViewerApp::cycleCamera() {
  // the scenario's camera, then free, then every camera of the model
  const mjModel* m = model_.get();
  camera_ = camera_ + 1 >= m->ncam ? -1 : camera_ + 1;
  if (camera_ < -1) camera_ = -1;
  render::FrameLayout l = layoutFor(src_, o_);
  if (camera_ == -1) {
    l.main = render::CameraSpec::free(render::CameraSpec{}.lookat_W, render::CameraSpec{}.distance,
                                      render::CameraSpec{}.azimuth, render::CameraSpec{}.elevation);
  } else {
    l.main = render::CameraSpec::named(mj_id2name(m, mjOBJ_CAMERA, camera_));
  }
  drawer_.setLayout(l);
  std::printf("view: camera %s\n", camera_ == -1 ? "free" : mj_id2name(m, mjOBJ_CAMERA, camera_));
  std::fflush(stdout);
}

void ViewerApp::freeCameraFromCurrent() {
  // a drag on a fixed camera: a free camera where that one looks from, so that the drag moves
  // it (MuJoCo's free camera sits at lookat - distance * forward, forward from azimuth and
  // elevation)
  mjvCamera& cam = drawer_.mainCamera();
  if (cam.type == mjCAMERA_FREE) return;
  const mjvGLCamera* gl = drawer_.scene().camera;
  mjtNum fwd[3], pos[3];
  for (int i = 0; i < 3; ++i) {
    fwd[i] = 0.5 * (gl[0].forward[i] + gl[1].forward[i]);
    pos[i] = 0.5 * (gl[0].pos[i] + gl[1].pos[i]);
  }
  mju_normalize3(fwd);
  const double dist = 1.0;  // m, the orbit's radius
  cam.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam.lookat[i] = pos[i] + dist * fwd[i];
  cam.distance = dist;
  cam.azimuth = std::atan2(fwd[1], fwd[0]) * 180.0 / M_PI;
  cam.elevation = std::asin(std::clamp<mjtNum>(fwd[2], -1.0, 1.0)) * 180.0 / M_PI;
  camera_ = -1;
}

void ViewerApp::selectAt(double x, double y) {
  const mjrRect vp = window_.viewport();
  const mjModel* m = model_.get();
  mjData* d = src_.data();
  mjtNum selpnt[3];
  int geom = -1, skin = -1;
  const int body = mjv_select(m, d, &drawer_.option(), static_cast<mjtNum>(vp.width) / vp.height,
                              x / vp.width, (vp.height - y) / vp.height, &drawer_.scene(), selpnt, &geom, &skin);
  mjvPerturb& p = drawer_.perturb();
  if (body > 0) {
    p.select = body;
    p.skinselect = skin;
    // the picked point in the body's frame
    mjtNum dif[3];
    mju_sub3(dif, selpnt, d->xpos + 3 * body);
    mju_mulMatTVec(p.localpos, d->xmat + 9 * body, dif, 3, 3);
    std::printf("view: selected body %s\n", mj_id2name(m, mjOBJ_BODY, body));
  } else {
    p.select = 0;
    p.skinselect = -1;
    std::printf("view: selection cleared\n");
  }
  p.active = 0;
  std::fflush(stdout);
}

void ViewerApp::seekBar(double x) {
  const mjrRect vp = window_.viewport();
  src_.seekFraction(x / std::max(1, vp.width), wallNow());
}

void ViewerApp::key(int key, int action, int mods) {
  if (action == GLFW_RELEASE) return;
  const double now = wallNow();
  switch (key) {
    case GLFW_KEY_SPACE:
      if (action == GLFW_PRESS) src_.togglePause(now);
      break;
    case GLFW_KEY_RIGHT: src_.arrow(+1, (mods & GLFW_MOD_SHIFT) != 0, now); break;
    case GLFW_KEY_LEFT: src_.arrow(-1, (mods & GLFW_MOD_SHIFT) != 0, now); break;
    case GLFW_KEY_BACKSPACE:
      if (action == GLFW_PRESS) {
        pushing_ = false;
        drawer_.perturb().active = 0;
        src_.restart(now);
        // the exit statistics are the restarted run's
        frames_ = 0;
        wall0_ = now;
        sim0_ = src_.time();
      }
      break;
    default: return;
  }
  std::fflush(stdout);
}

void ViewerApp::character(unsigned c) {
  const double now = wallNow();
  switch (c) {
    case '+':
    case '=': {
      const double s = src_.speed();
      src_.setSpeed(std::isinf(s) ? s : std::min(s * 2.0, 1024.0), now);
      break;
    }
    case '-': {
      const double s = src_.speed();
      src_.setSpeed(std::isinf(s) ? 64.0 : std::max(s / 2.0, 1.0 / 64.0), now);
      break;
    }
    case 'h': help_ = !help_; break;
    case 's': screenshot_due_ = true; break;
    case 'c': cycleCamera(); break;
    case 'f':
      forces_ = !forces_;
      std::printf("view: contact forces %s\n", forces_ ? "shown" : "hidden");
      break;
    case 't':
      // the sites' frames: the trocar frame (+z the tissue normal), the incision, the tool tip
      // and the flange
      site_frames_ = !site_frames_;
      drawer_.option().frame = site_frames_ ? mjFRAME_SITE : mjFRAME_NONE;
      std::printf("view: site frames %s\n", site_frames_ ? "shown" : "hidden");
      break;
    default: return;
  }
  std::fflush(stdout);
}

void ViewerApp::button(int button, int action, int mods, double x, double y) {
  const bool down = action == GLFW_PRESS;
  if (button == GLFW_MOUSE_BUTTON_LEFT) left_ = down;
  if (button == GLFW_MOUSE_BUTTON_RIGHT) right_ = down;
  if (button == GLFW_MOUSE_BUTTON_MIDDLE) middle_ = down;
  last_x_ = x;
  last_y_ = y;
  const mjrRect vp = window_.viewport();
  if (!down) {
    bar_drag_ = false;
    if (pushing_ && !left_ && !right_) {
      pushing_ = false;
      drawer_.perturb().active = 0;
      std::string why;
      src_.push(nullptr, why);
      std::fflush(stdout);
    }
    return;
  }
  // the replay's time bar
  if (src_.replay() && !o_.video_frame && button == GLFW_MOUSE_BUTTON_LEFT && y >= vp.height - kBarHeight) {
    bar_drag_ = true;
    seekBar(x);
    return;
  }
  // ctrl + drag: push the selected body
  if ((mods & GLFW_MOD_CONTROL) && (button == GLFW_MOUSE_BUTTON_LEFT || button == GLFW_MOUSE_BUTTON_RIGHT)) {
    mjvPerturb& p = drawer_.perturb();
    if (p.select <= 0) {
      std::printf("view: nothing selected to push (double-click a body first)\n");
    } else {
      mjv_initPerturb(model_.get(), src_.data(), &drawer_.scene(), &p);
      p.active = mjPERT_TRANSLATE;
      std::string why;
      if (src_.push(&p, why)) {
        pushing_ = true;
      } else {
        p.active = 0;
        std::printf("view: no push: %s\n", why.c_str());
      }
    }
    std::fflush(stdout);
    return;
  }
  // double-click: select
  if (button == GLFW_MOUSE_BUTTON_LEFT) {
    const double now = wallNow();
    if (click_t_ >= 0.0 && now - click_t_ < kDoubleClickS && std::abs(x - click_x_) < 6 && std::abs(y - click_y_) < 6) {
      selectAt(x, y);
      click_t_ = -1.0;
    } else {
      click_t_ = now;
      click_x_ = x;
      click_y_ = y;
    }
  }
}

void ViewerApp::cursor(double x, double y) {
  const double dx = x - last_x_;
  const double dy = y - last_y_;
  last_x_ = x;
  last_y_ = y;
  if (!left_ && !right_ && !middle_) return;
  const mjrRect vp = window_.viewport();
  if (bar_drag_) {
    seekBar(x);
    return;
  }
  const bool shift = window_.keyDown(GLFW_KEY_LEFT_SHIFT) || window_.keyDown(GLFW_KEY_RIGHT_SHIFT);
  const double h = std::max(1, vp.height);
  if (pushing_) {
    mjv_movePerturb(model_.get(), src_.data(), shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V, dx / h, dy / h,
                    &drawer_.scene(), &drawer_.perturb());
    return;
  }
  int action = mjMOUSE_NONE;
  if (right_) {
    action = shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V;
  } else if (left_) {
    action = shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V;
  } else {
    action = mjMOUSE_ZOOM;
  }
  freeCameraFromCurrent();
  mjv_moveCamera(model_.get(), action, dx / h, dy / h, &drawer_.scene(), &drawer_.mainCamera());
}

void ViewerApp::scroll(double dy) {
  freeCameraFromCurrent();
  mjv_moveCamera(model_.get(), mjMOUSE_ZOOM, 0.0, -0.05 * dy, &drawer_.scene(), &drawer_.mainCamera());
}

}  // namespace rcmsim::viewer
