#include "rcmsim/render/plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "plot_canvas.hpp"
#include "rcmsim/render/render_error.hpp"

namespace rcmsim::render {

namespace {

constexpr float kRcmRgb[3] = {0.85f, 0.10f, 0.10f};   // red
constexpr float kPathRgb[3] = {0.10f, 0.25f, 0.90f};  // blue
constexpr float kSwitchRgb[3] = {0.45f, 0.45f, 0.45f};  // grey (its legend text stays legible)
constexpr float kRefRgb[3] = {0.10f, 0.35f, 1.00f};   // blue: reference path
constexpr float kTipRgb[3] = {0.0f, 0.0f, 0.0f};      // black: actual tip

void checkOptions(const PlotOptions& o) {
  std::ostringstream msg;
  if (o.width < 200 || o.width > 4096 || o.height < 100 || o.height > 4096) {
    msg << "plot size: " << o.width << "x" << o.height
        << " must be in [200, 4096] x [100, 4096] px";
    throw RenderError(msg.str());
  }
}

void setLine(mjvFigure& f, int line, const char* name, const float rgb[3]) {
  std::strncpy(f.linename[line], name, sizeof(f.linename[line]) - 1);
  for (int c = 0; c < 3; ++c) f.linergb[line][c] = rgb[c];
}

void setText(char* dst, std::size_t size, const std::string& text) {
  std::strncpy(dst, text.c_str(), size - 1);
  dst[size - 1] = '\0';
}

// one series decimated to at most mjMAXLINEPNT points: each bucket keeps its largest value,
// so that error peaks survive
void fillSeries(mjvFigure& f, int line, const std::vector<double>& x, const std::vector<float>& y,
                std::size_t begin, std::size_t end) {
  const std::size_t n = end - begin;
  const std::size_t stride = std::max<std::size_t>(1, (n + mjMAXLINEPNT - 1) / mjMAXLINEPNT);
  int k = 0;
  for (std::size_t b = begin; b < end && k < mjMAXLINEPNT; b += stride) {
    std::size_t best = b;
    for (std::size_t i = b; i < std::min(end, b + stride); ++i) {
      if (y[i] > y[best]) best = i;
    }
    f.linedata[line][2 * k] = static_cast<float>(x[best]);
    f.linedata[line][2 * k + 1] = y[best];
    ++k;
  }
  f.linepnt[line] = k;
}

struct Range {
  double lo{std::numeric_limits<double>::infinity()};
  double hi{-std::numeric_limits<double>::infinity()};
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

// draws one error panel over samples [begin, end)
void errorPanel(detail::PlotCanvas& canvas, const mjrRect& rect, const std::string& title,
                const std::vector<double>& t, const std::vector<float>& rcm,
                const std::vector<float>& path, std::size_t begin, std::size_t end,
                double t_switch_s, bool log_y) {
  auto fig = detail::makePrintFigure();
  mjvFigure& f = *fig;
  setText(f.title, sizeof(f.title), title);
  setText(f.xlabel, sizeof(f.xlabel), "time [s]");
  setText(f.xformat, sizeof(f.xformat), "%.3g");
  setText(f.yformat, sizeof(f.yformat), log_y ? "%.1f" : "%.4g");
  setLine(f, 0, "RCM error ", kRcmRgb);
  setLine(f, 1, "task error ", kPathRgb);  // |TR| in the approach, path error in the insertion
  fillSeries(f, 0, t, rcm, begin, end);
  fillSeries(f, 1, t, path, begin, end);

  // axis ranges from the data
  Range xr;
  Range yr;
  xr.add(t[begin]);
  xr.add(t[end - 1]);
  for (std::size_t i = begin; i < end; ++i) {
    yr.add(rcm[i]);
    yr.add(path[i]);
  }
  if (!log_y) yr.lo = std::min(yr.lo, 0.0);
  if (log_y) {
    yr.lo = std::floor(yr.lo);
    yr.hi = std::ceil(yr.hi);
  } else {
    yr.hi = yr.hi + 0.05 * (yr.hi - yr.lo);
  }
  if (!(yr.hi > yr.lo)) yr.hi = yr.lo + 1.0;
  if (!(xr.hi > xr.lo)) xr.hi = xr.lo + 1.0;

  // the approach/insertion switch as a vertical line
  if (std::isfinite(t_switch_s) && t_switch_s >= xr.lo && t_switch_s <= xr.hi) {
    setLine(f, 2, "approach | insertion ", kSwitchRgb);
    f.linedata[2][0] = static_cast<float>(t_switch_s);
    f.linedata[2][1] = static_cast<float>(yr.lo);
    f.linedata[2][2] = static_cast<float>(t_switch_s);
    f.linedata[2][3] = static_cast<float>(yr.hi);
    f.linepnt[2] = 2;
  }
  f.range[0][0] = static_cast<float>(xr.lo);
  f.range[0][1] = static_cast<float>(xr.hi);
  f.range[1][0] = static_cast<float>(yr.lo);
  f.range[1][1] = static_cast<float>(yr.hi);
  canvas.figure(rect, &f);
}

void checkPoints(const std::vector<Eigen::Vector3d>& pts, const char* what) {
  if (pts.empty()) throw RenderError(std::string("path plot: ") + what + " is empty");
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!pts[i].allFinite()) {
      throw RenderError(std::string("path plot: ") + what + " point " + std::to_string(i) +
                        " is not finite");
    }
  }
}

void fillProjection(mjvFigure& f, int line, const std::vector<Eigen::Vector3d>& pts,
                    const Eigen::Vector3d& origin_W, int axis_x, Range& xr, Range& yr) {
  const std::size_t n = pts.size();
  const std::size_t stride = std::max<std::size_t>(1, (n + mjMAXLINEPNT - 2) / (mjMAXLINEPNT - 1));
  int k = 0;
  for (std::size_t i = 0; i < n && k < mjMAXLINEPNT; i += stride) {
    const Eigen::Vector3d p_mm = 1e3 * (pts[i] - origin_W);
    f.linedata[line][2 * k] = static_cast<float>(p_mm[axis_x]);
    f.linedata[line][2 * k + 1] = static_cast<float>(p_mm.z());
    xr.add(p_mm[axis_x]);
    yr.add(p_mm.z());
    ++k;
  }
  f.linepnt[line] = k;
}

}  // namespace

void writeErrorPlot(const std::string& png_path, const std::vector<double>& t_s,
                    const std::vector<double>& rcm_error_m, const std::vector<double>& path_error_m,
                    double t_switch_s, const PlotOptions& options) {
  checkOptions(options);
  const std::size_t n = t_s.size();
  if (n < 2) throw RenderError("error plot: need at least 2 samples, got " + std::to_string(n));
  if (rcm_error_m.size() != n || path_error_m.size() != n) {
    std::ostringstream msg;
    msg << "error plot: expected " << n << " samples in rcm and path errors, got "
        << rcm_error_m.size() << " and " << path_error_m.size();
    throw RenderError(msg.str());
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t_s[i]) || !std::isfinite(rcm_error_m[i]) ||
        !std::isfinite(path_error_m[i])) {
      throw RenderError("error plot: sample " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && t_s[i] < t_s[i - 1]) {
      throw RenderError("error plot: time decreases at sample " + std::to_string(i));
    }
  }

  // errors in um (or log10 um), with a floor so that zero stays drawable on a log axis
  const auto scale = [](double v_m, bool log_y) {
    const double um = std::abs(v_m) * 1e6;
    return static_cast<float>(log_y ? std::log10(std::max(um, 1e-3)) : um);
  };
  std::vector<float> rcm(n);
  std::vector<float> path(n);
  std::vector<float> rcm_log(n);
  std::vector<float> path_log(n);
  for (std::size_t i = 0; i < n; ++i) {
    rcm[i] = scale(rcm_error_m[i], options.log_y);
    path[i] = scale(path_error_m[i], options.log_y);
    rcm_log[i] = scale(rcm_error_m[i], true);
    path_log[i] = scale(path_error_m[i], true);
  }

  detail::PlotCanvas canvas(options.width, options.height);
  canvas.clear();
  const std::string unit = options.log_y ? "log10(error / um)" : "error [um]";
  const std::size_t first_insertion =
      std::isfinite(t_switch_s)
          ? static_cast<std::size_t>(std::lower_bound(t_s.begin(), t_s.end(), t_switch_s) -
                                     t_s.begin())
          : n;
  const bool split = first_insertion > 0 && first_insertion + 1 < n;
  if (!split) {
    errorPanel(canvas, mjrRect{0, 0, options.width, options.height}, "whole run: " + unit, t_s, rcm,
               path, 0, n, t_switch_s, options.log_y);
  } else {
    // (a) whole run with the switch marked, (b) insertion phase only, on a log axis: its errors
    // span micrometres, and its first step (the tip up to the approach tolerance from the
    // path's start) would flatten a linear axis
    const int half = options.width / 2;
    errorPanel(canvas, mjrRect{0, 0, half, options.height}, "(a) whole run: " + unit, t_s, rcm,
               path, 0, n, t_switch_s, options.log_y);
    errorPanel(canvas, mjrRect{half, 0, options.width - half, options.height},
               "(b) insertion phase: log10(error / um)", t_s, rcm_log, path_log, first_insertion, n,
               std::numeric_limits<double>::quiet_NaN(), true);
  }
  canvas.savePng(png_path);
}

void writeCompareErrorPlot(const std::string& png_path, const std::vector<ErrorSeries>& runs,
                           const PlotOptions& options) {
  checkOptions(options);
  static constexpr float kPalette[8][3] = {{0.85f, 0.10f, 0.10f}, {0.10f, 0.25f, 0.90f},
                                           {0.05f, 0.55f, 0.15f}, {0.60f, 0.20f, 0.70f},
                                           {0.95f, 0.55f, 0.05f}, {0.0f, 0.0f, 0.0f},
                                           {0.20f, 0.70f, 0.80f}, {0.55f, 0.35f, 0.15f}};
  if (runs.empty() || runs.size() > 8) {
    throw RenderError("compare plot: need 1 to 8 runs, got " + std::to_string(runs.size()));
  }
  detail::PlotCanvas canvas(options.width, options.height);
  canvas.clear();
  const int half = options.width / 2;
  for (int panel = 0; panel < 2; ++panel) {
    auto fig = detail::makePrintFigure();
    mjvFigure& f = *fig;
    setText(f.title, sizeof(f.title),
            panel == 0 ? "(a) RCM error, insertion: log10(error / um)"
                       : "(b) path error, insertion: log10(error / um)");
    setText(f.xlabel, sizeof(f.xlabel), "time [s]");
    setText(f.xformat, sizeof(f.xformat), "%.3g");
    setText(f.yformat, sizeof(f.yformat), "%.1f");
    Range xr;
    Range yr;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const ErrorSeries& run = runs[r];
      const std::vector<double>& err = panel == 0 ? run.rcm_error_m : run.path_error_m;
      if (err.size() != run.t_s.size()) {
        throw RenderError("compare plot: " + run.name + ": " + std::to_string(run.t_s.size()) +
                          " times but " + std::to_string(err.size()) + " errors");
      }
      setLine(f, static_cast<int>(r), (run.name + " ").c_str(), kPalette[r]);
      if (run.t_switch_s < 0.0) continue;
      const std::size_t begin = static_cast<std::size_t>(
          std::lower_bound(run.t_s.begin(), run.t_s.end(), run.t_switch_s) - run.t_s.begin());
      std::vector<float> y(err.size(), 0.0f);
      for (std::size_t i = begin; i < err.size(); ++i) {
        if (!std::isfinite(err[i]) || !std::isfinite(run.t_s[i])) {
          throw RenderError("compare plot: " + run.name + ": sample " + std::to_string(i) +
                            " is not finite");
        }
        y[i] = static_cast<float>(std::log10(std::max(std::abs(err[i]) * 1e6, 1e-3)));
        xr.add(run.t_s[i]);
        yr.add(y[i]);
      }
      if (begin < err.size()) fillSeries(f, static_cast<int>(r), run.t_s, y, begin, err.size());
    }
    if (!(xr.hi > xr.lo)) xr = Range{0.0, 1.0};
    if (!(yr.hi >= yr.lo)) yr = Range{0.0, 1.0};
    yr.lo = std::floor(yr.lo);
    yr.hi = std::ceil(yr.hi);
    if (!(yr.hi > yr.lo)) yr.hi = yr.lo + 1.0;
    f.range[0][0] = static_cast<float>(xr.lo);
    f.range[0][1] = static_cast<float>(xr.hi);
    f.range[1][0] = static_cast<float>(yr.lo);
    f.range[1][1] = static_cast<float>(yr.hi);
    canvas.figure(panel == 0 ? mjrRect{0, 0, half, options.height}
                             : mjrRect{half, 0, options.width - half, options.height},
                  &f);
  }
  canvas.savePng(png_path);
}

void writePathPlot(const std::string& png_path, const std::vector<Eigen::Vector3d>& ref_points_W,
                   const std::vector<Eigen::Vector3d>& tip_points_W,
                   const Eigen::Vector3d& origin_W, const PlotOptions& options) {
  checkOptions(options);
  checkPoints(ref_points_W, "reference path");
  checkPoints(tip_points_W, "tip trajectory");
  if (!origin_W.allFinite()) throw RenderError("path plot: origin is not finite");

  detail::PlotCanvas canvas(options.width, options.height);
  canvas.clear();
  const int half = options.width / 2;
  const char* const titles[2] = {"x-z projection (world) [mm]", "y-z projection (world) [mm]"};
  const char* const xlabels[2] = {"x [mm]", "y [mm]"};
  for (int panel = 0; panel < 2; ++panel) {
    const mjrRect rect = panel == 0 ? mjrRect{0, 0, half, options.height}
                                    : mjrRect{half, 0, options.width - half, options.height};
    auto fig = detail::makePrintFigure();
    mjvFigure& f = *fig;
    setText(f.title, sizeof(f.title), titles[panel]);
    setText(f.xlabel, sizeof(f.xlabel), xlabels[panel]);
    setText(f.xformat, sizeof(f.xformat), "%.3g");
    setText(f.yformat, sizeof(f.yformat), "%.3g");
    setLine(f, 0, "reference ", kRefRgb);
    setLine(f, 1, "tool tip ", kTipRgb);
    Range xr;
    Range yr;
    fillProjection(f, 0, ref_points_W, origin_W, panel, xr, yr);
    fillProjection(f, 1, tip_points_W, origin_W, panel, xr, yr);

    // equal mm per pixel on both axes: draw once to learn the plot area, then set ranges
    const double cx = 0.5 * (xr.lo + xr.hi);
    const double cy = 0.5 * (yr.lo + yr.hi);
    double span_x = std::max(1.1 * (xr.hi - xr.lo), 1e-3);
    double span_y = std::max(1.1 * (yr.hi - yr.lo), 1e-3);
    f.range[0][0] = static_cast<float>(cx - 0.5 * span_x);
    f.range[0][1] = static_cast<float>(cx + 0.5 * span_x);
    f.range[1][0] = static_cast<float>(cy - 0.5 * span_y);
    f.range[1][1] = static_cast<float>(cy + 0.5 * span_y);
    canvas.figure(rect, &f);
    const double px_x = std::max(1, f.xaxispixel[1] - f.xaxispixel[0]);
    const double px_y = std::max(1, f.yaxispixel[1] - f.yaxispixel[0]);
    const double mm_per_px = std::max(span_x / px_x, span_y / px_y);
    span_x = mm_per_px * px_x;
    span_y = mm_per_px * px_y;
    f.range[0][0] = static_cast<float>(cx - 0.5 * span_x);
    f.range[0][1] = static_cast<float>(cx + 0.5 * span_x);
    f.range[1][0] = static_cast<float>(cy - 0.5 * span_y);
    f.range[1][1] = static_cast<float>(cy + 0.5 * span_y);
    canvas.clear(rect);
    canvas.figure(rect, &f);
  }
  canvas.savePng(png_path);
}

}  // namespace rcmsim::render
