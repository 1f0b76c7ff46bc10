#include "rcmsim/render/live_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace rcmsim::render {

namespace {
constexpr float kRcmRgb[3] = {1.0f, 0.45f, 0.1f};   // orange
constexpr float kPathRgb[3] = {0.2f, 0.75f, 1.0f};  // light blue
constexpr double kFloor_um = 1e-3;                  // 1 nm
}  // namespace

LiveErrorFigure::LiveErrorFigure() : fig_(std::make_unique<mjvFigure>()) {
  mjv_defaultFigure(fig_.get());
  mjvFigure& f = *fig_;
  f.flg_legend = 1;
  f.flg_extend = 1;
  f.flg_ticklabel[0] = 1;
  f.flg_ticklabel[1] = 1;
  f.gridsize[0] = 3;
  f.gridsize[1] = 3;
  f.linewidth = 2.0f;
  f.figurergba[3] = 0.6f;  // translucent background over the scene
  f.panergba[3] = 0.6f;
  // log10 of um: the approach's 1e5 um and the insertion's um both stay readable
  std::strncpy(f.title, "log10(error / um)", sizeof(f.title) - 1);
  std::strncpy(f.xlabel, "t [s]", sizeof(f.xlabel) - 1);
  std::strncpy(f.xformat, "%.1f", sizeof(f.xformat) - 1);
  std::strncpy(f.yformat, "%.1f", sizeof(f.yformat) - 1);
  std::strncpy(f.minwidth, "00000", sizeof(f.minwidth) - 1);
  std::strncpy(f.linename[0], "RCM", sizeof(f.linename[0]) - 1);
  std::strncpy(f.linename[1], "path", sizeof(f.linename[1]) - 1);
  for (int c = 0; c < 3; ++c) {
    f.linergb[0][c] = kRcmRgb[c];
    f.linergb[1][c] = kPathRgb[c];
  }
  // automatic ranges (min >= max)
  f.range[0][0] = 0.0f;
  f.range[0][1] = 0.0f;
  f.range[1][0] = 0.0f;
  f.range[1][1] = 0.0f;
}

LiveErrorFigure::~LiveErrorFigure() = default;

float LiveErrorFigure::plotValue(double error_m) {
  // log10(um), floored at 1 nm (-3) so that a zero (or the approach's undefined path error)
  // stays on the axis
  const double um = std::isfinite(error_m) ? std::abs(error_m) * 1e6 : 0.0;
  return static_cast<float>(std::log10(std::max(um, kFloor_um)));
}

void LiveErrorFigure::push(double t_s, double rcm_error_m, double path_error_m) {
  t_[head_] = t_s;
  rcm_um_[head_] = plotValue(rcm_error_m);
  path_um_[head_] = plotValue(path_error_m);
  head_ = (head_ + 1) % kCapacity;
  if (count_ < kCapacity) ++count_;
}

void LiveErrorFigure::draw(const mjrRect& viewport, const mjrContext* con) {
  mjvFigure& f = *fig_;
  // unroll the ring, oldest sample first
  const int oldest = (head_ + kCapacity - count_) % kCapacity;
  for (int k = 0; k < count_; ++k) {
    const int i = (oldest + k) % kCapacity;
    f.linedata[0][2 * k] = static_cast<float>(t_[i]);
    f.linedata[0][2 * k + 1] = rcm_um_[i];
    f.linedata[1][2 * k] = static_cast<float>(t_[i]);
    f.linedata[1][2 * k + 1] = path_um_[i];
  }
  f.linepnt[0] = count_;
  f.linepnt[1] = count_;
  // reset automatic ranges so that the plot follows the window
  f.range[0][0] = f.range[0][1] = 0.0f;
  f.range[1][0] = f.range[1][1] = 0.0f;
  mjr_figure(viewport, &f, con);
}

}  // namespace rcmsim::render
