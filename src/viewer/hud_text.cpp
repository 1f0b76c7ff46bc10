#include "rcmsim/viewer/hud_text.hpp"

#include <cmath>
#include <cstring>
#include <cstdio>

#include "rcmsim/render/overlay_state.hpp"

namespace rcmsim::viewer {
namespace {

void ratio(double r, char* buf, std::size_t n) {
  if (std::isfinite(r)) {
    std::snprintf(buf, n, "%.2f", r);
  } else {
    std::snprintf(buf, n, "-");
  }
}

}  // namespace

void formatHud(const HudValues& v, char* labels, std::size_t labels_size, char* values,
               std::size_t values_size) {
  char rcm[32], path[32], force[32], vr[16], ar[16], jr[16], speed[32], rt[32], push[48];
  render::formatLengthUm(v.rcm_error_m, rcm, sizeof rcm);
  if (std::isfinite(v.path_error_m)) {
    render::formatLengthUm(v.path_error_m, path, sizeof path);
  } else {
    std::snprintf(path, sizeof path, "-");
  }
  if (std::isfinite(v.trocar_force_n)) {
    std::snprintf(force, sizeof force, "%.3f N", v.trocar_force_n);
  } else {
    std::snprintf(force, sizeof force, "- (kinematic)");
  }
  ratio(v.velocity_ratio, vr, sizeof vr);
  ratio(v.acceleration_ratio, ar, sizeof ar);
  ratio(v.jerk_ratio, jr, sizeof jr);
  if (std::isinf(v.speed)) {
    std::snprintf(speed, sizeof speed, "max");
  } else {
    std::snprintf(speed, sizeof speed, "%gx", v.speed);
  }
  if (std::isfinite(v.realtime_factor)) {
    std::snprintf(rt, sizeof rt, "%.2fx real time", v.realtime_factor);
  } else {
    std::snprintf(rt, sizeof rt, "-");
  }
  if (v.perturbations >= 0) {
    std::snprintf(push, sizeof push, "%.2f N (%lld so far)", v.perturbation_n, v.perturbations);
  } else {
    std::snprintf(push, sizeof push, "%.2f N", v.perturbation_n);
  }
  std::snprintf(labels, labels_size,
                "state\ntime\nphase\nRCM error\npath error\ntrocar force\nspeed_scale\n"
                "cmd vel/acc/jerk\nlimited steps\npush\nspeed\nrate\nselected");
  std::snprintf(values, values_size,
                "%s\n%.3f / %.3f s\n%s\n%s\n%s\n%s\n%.3f\n%s / %s / %s\n%lld\n%s\n%s\n%s\n%s",
                v.state, v.t_s, v.t_end_s, v.phase, rcm, path, force, v.speed_scale, vr, ar, jr,
                v.limited_steps, push, speed, rt, v.selected[0] ? v.selected : "-");
  // a scenario with a patient: its clearance last
  if (std::isfinite(v.clearance_m)) {
    const std::size_t nl = std::strlen(labels), nv = std::strlen(values);
    if (nl < labels_size) std::snprintf(labels + nl, labels_size - nl, "\nclearance");
    if (nv < values_size) std::snprintf(values + nv, values_size - nv, "\n%.1f mm", 1e3 * v.clearance_m);
  }
}

const char* helpLabels(bool replay) {
  return replay ? "space\nleft / right\nshift+left/right\ntime bar\n+ / -\nc\nf\nt\nh\ns\n"
                  "left drag\nright drag\nscroll\nclose window"
                : "space\nright\nbackspace\n+ / -\nc\nf\nt\nh\ns\nleft drag\nright drag\nscroll\n"
                  "double-click\nctrl+drag\nclose window";
}

const char* helpValues(bool replay) {
  return replay ? "play / pause\nseek one logged row\nseek 1 s\nclick or drag: seek\nspeed x2 / /2\n"
                  "next camera\ncontact forces\nsite frames\nthis help\nscreenshot PNG\norbit\npan\n"
                  "zoom\nquit"
                : "pause / resume\nstep one control period (paused)\nrestart\nspeed x2 / /2\n"
                  "next camera\ncontact forces\nsite frames\nthis help\nscreenshot PNG\norbit\npan\n"
                  "zoom\nselect a body\npush the selected body\nend the run (outputs marked closed)";
}

}  // namespace rcmsim::viewer
