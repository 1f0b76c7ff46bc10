#include "rcmsim/render/heatmap.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <sstream>

#include "plot_canvas.hpp"
#include "rcmsim/render/gl_context.hpp"
#include "rcmsim/render/png_writer.hpp"
#include "rcmsim/render/render_error.hpp"

namespace rcmsim::render {

namespace {

// a viridis-like map: dark purple -> blue -> green -> yellow, lightness rising monotonically,
// as 11 control points (t = 0, 0.1, ..., 1) interpolated linearly in RGB
constexpr float kColorTable[11][3] = {
    {0.267f, 0.005f, 0.329f}, {0.283f, 0.131f, 0.449f}, {0.262f, 0.242f, 0.521f},
    {0.220f, 0.343f, 0.549f}, {0.177f, 0.437f, 0.558f}, {0.143f, 0.523f, 0.556f},
    {0.120f, 0.607f, 0.540f}, {0.166f, 0.691f, 0.497f}, {0.320f, 0.770f, 0.410f},
    {0.600f, 0.840f, 0.250f}, {0.993f, 0.906f, 0.144f}};
constexpr float kMissingRgb[3] = {0.60f, 0.60f, 0.60f};  // grey: failed or missing point
constexpr float kTextRgb[3] = {0.0f, 0.0f, 0.0f};

std::string formatValue(double v, int digits = 4) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
  return buf;
}

// every stride-th of n ticks, starting at the first, and the last one (replacing the one
// before it when they would be closer than stride)
std::vector<std::size_t> tickIndices(std::size_t n, std::size_t stride) {
  std::vector<std::size_t> ticks;
  for (std::size_t i = 0; i < n; i += stride) ticks.push_back(i);
  if (ticks.back() != n - 1) {
    if (ticks.size() > 1 && n - 1 - ticks.back() < stride) ticks.pop_back();
    ticks.push_back(n - 1);
  }
  return ticks;
}

// the shared off-screen canvas: rectangles, text and PNG output
using Canvas = detail::PlotCanvas;

void checkInput(const HeatmapData& d, const HeatmapOptions& o) {
  std::ostringstream msg;
  if (o.width < 300 || o.width > 4096 || o.height < 200 || o.height > 4096) {
    msg << "heatmap size: " << o.width << "x" << o.height
        << " must be in [300, 4096] x [200, 4096] px";
  } else if (d.x.empty() || d.y.empty()) {
    msg << "heatmap: empty axis (x has " << d.x.size() << " values, y has " << d.y.size() << ")";
  } else if (d.values.size() != d.x.size() * d.y.size()) {
    msg << "heatmap: expected " << d.x.size() * d.y.size() << " values (" << d.x.size() << " x * "
        << d.y.size() << " y), got " << d.values.size();
  } else if (!d.x_text.empty() && d.x_text.size() != d.x.size()) {
    msg << "heatmap: expected " << d.x.size() << " x tick texts, got " << d.x_text.size();
  } else if (!d.y_text.empty() && d.y_text.size() != d.y.size()) {
    msg << "heatmap: expected " << d.y.size() << " y tick texts, got " << d.y_text.size();
  } else {
    for (std::size_t k = 0; k < d.values.size(); ++k) {
      const double v = d.values[k];
      if (std::isinf(v) || (o.log_scale && std::isfinite(v) && v <= 0.0)) {
        msg << "heatmap: value " << v << " at (x index " << k % d.x.size() << ", y index "
            << k / d.x.size() << ") must be " << (o.log_scale ? "> 0 (log scale)" : "finite")
            << " or NaN";
        break;
      }
    }
  }
  if (!msg.str().empty()) throw RenderError(msg.str());
}

// the pixel column/row boundaries of n cells spread over [lo, lo + span)
int cellEdge(int lo, int span, std::size_t n, std::size_t i) {
  return lo + static_cast<int>(std::lround(static_cast<double>(span) * static_cast<double>(i) /
                                           static_cast<double>(n)));
}

}  // namespace

void heatmapColor(double t, float rgb[3]) {
  if (!(t > 0.0)) t = 0.0;  // also NaN
  if (t > 1.0) t = 1.0;
  const double s = t * 10.0;
  const int k = std::min(9, static_cast<int>(s));
  const float f = static_cast<float>(s - k);
  for (int c = 0; c < 3; ++c) {
    rgb[c] = kColorTable[k][c] + f * (kColorTable[k + 1][c] - kColorTable[k][c]);
  }
}

void writeHeatmap(const std::string& png_path, const HeatmapData& data,
                  const HeatmapOptions& options) {
  checkInput(data, options);
  const std::size_t nx = data.x.size();
  const std::size_t ny = data.y.size();

  // colour range over the finite values (log10 with log_scale)
  const auto scaled = [&](double v) { return options.log_scale ? std::log10(v) : v; };
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  std::size_t missing = 0;
  for (double v : data.values) {
    if (std::isnan(v)) {
      ++missing;
      continue;
    }
    lo = std::min(lo, scaled(v));
    hi = std::max(hi, scaled(v));
  }
  const bool any_finite = missing < data.values.size();
  const auto colorT = [&](double v) { return hi > lo ? (scaled(v) - lo) / (hi - lo) : 0.5; };
  const auto unscaled = [&](double s) { return options.log_scale ? std::pow(10.0, s) : s; };

  // fonts scale with the image so that text stays readable at any size
  const int short_side = std::min(options.width, options.height * 5 / 4);
  const int font_scale = short_side >= 1500  ? mjFONTSCALE_300
                         : short_side >= 900 ? mjFONTSCALE_200
                         : short_side >= 600 ? mjFONTSCALE_150
                                             : mjFONTSCALE_100;
  Canvas canvas(options.width, options.height, font_scale);
  const float white[3] = {1.0f, 1.0f, 1.0f};
  canvas.rect(0, 0, options.width, options.height, white);

  const int ch = canvas.charHeight(false);
  const int chb = canvas.charHeight(true);
  const int pad = std::max(4, ch / 2);

  // tick texts
  std::vector<std::string> xt(nx), yt(ny);
  for (std::size_t i = 0; i < nx; ++i)
    xt[i] = data.x_text.empty() ? formatValue(data.x[i], 3) : data.x_text[i];
  for (std::size_t j = 0; j < ny; ++j)
    yt[j] = data.y_text.empty() ? formatValue(data.y[j], 3) : data.y_text[j];
  int ytick_w = 0;
  for (const auto& s : yt) ytick_w = std::max(ytick_w, canvas.textWidth(s, false));
  int xtick_w = 0;
  for (const auto& s : xt) xtick_w = std::max(xtick_w, canvas.textWidth(s, false));

  // colour bar labels: 5 ticks from the minimum to the maximum
  constexpr int kBarTicks = 5;
  std::vector<std::string> bar_text;
  if (any_finite) {
    for (int k = 0; k < kBarTicks; ++k) {
      const double s = hi > lo ? lo + (hi - lo) * k / (kBarTicks - 1) : lo;
      bar_text.push_back(formatValue(unscaled(s)));
      if (!(hi > lo)) break;
    }
  }
  const std::string missing_text = "failed";
  int bar_label_w = missing > 0 ? canvas.textWidth(missing_text, false) : 0;
  for (const auto& s : bar_text) bar_label_w = std::max(bar_label_w, canvas.textWidth(s, false));

  // layout, px, GL convention (origin bottom left)
  const int top_title = chb + 2 * pad;  // title band
  const int top_label = ch + 2 * pad;   // y-axis label (and unit) band
  const int bottom = 2 * (ch + pad) + 2 * pad;
  const int left = ytick_w + 2 * pad;
  const int bar_w = options.colorbar ? std::max(16, ch + ch / 2) : 0;
  const int right = options.colorbar ? 3 * pad + bar_w + pad + bar_label_w + pad : 2 * pad;
  const int plot_x = left;
  const int plot_y = bottom;
  const int plot_w = options.width - left - right;
  const int plot_h = options.height - bottom - top_title - top_label;
  if (plot_w < static_cast<int>(nx) || plot_h < static_cast<int>(ny) || plot_w < 20 ||
      plot_h < 20) {
    std::ostringstream msg;
    msg << "heatmap size: " << options.width << "x" << options.height << " px leaves " << plot_w
        << "x" << plot_h << " px for " << nx << "x" << ny << " cells (make the image larger)";
    throw RenderError(msg.str());
  }

  // frame and cells
  const float black[3] = {0.0f, 0.0f, 0.0f};
  canvas.rect(plot_x - 1, plot_y - 1, plot_w + 2, plot_h + 2, black);
  const int cell_w_min = plot_w / static_cast<int>(nx);
  const int cell_h_min = plot_h / static_cast<int>(ny);
  for (std::size_t j = 0; j < ny; ++j) {
    const int y0 = cellEdge(plot_y, plot_h, ny, j);
    const int y1 = cellEdge(plot_y, plot_h, ny, j + 1);
    for (std::size_t i = 0; i < nx; ++i) {
      const int x0 = cellEdge(plot_x, plot_w, nx, i);
      const int x1 = cellEdge(plot_x, plot_w, nx, i + 1);
      const double v = data.values[j * nx + i];
      float rgb[3];
      if (std::isnan(v)) {
        std::copy(kMissingRgb, kMissingRgb + 3, rgb);
      } else {
        heatmapColor(colorT(v), rgb);
      }
      canvas.rect(x0, y0, x1 - x0, y1 - y0, rgb);
      if (options.cell_values && !std::isnan(v)) {
        const std::string s = formatValue(v, 3);
        if (canvas.textWidth(s, false) + 2 * pad <= cell_w_min && ch + pad <= cell_h_min) {
          const float* fg = colorT(v) < 0.55 ? white : black;
          canvas.text(s, (x0 + x1) / 2, (y0 + y1) / 2, 0, false, fg, rgb);
        }
      }
    }
  }

  // x ticks: every k-th cell so that texts do not overlap
  const int xstride =
      std::max(1, (xtick_w + 2 * pad + std::max(1, cell_w_min) - 1) / std::max(1, cell_w_min));
  const int xtick_y = plot_y - pad - ch / 2 - 1;
  for (const std::size_t i : tickIndices(nx, static_cast<std::size_t>(xstride))) {
    const int xc = (cellEdge(plot_x, plot_w, nx, i) + cellEdge(plot_x, plot_w, nx, i + 1)) / 2;
    canvas.rect(xc, plot_y - pad / 2 - 1, 1, pad / 2, black);
    canvas.text(xt[i], xc, xtick_y, 0, false, kTextRgb, white);
  }
  canvas.text(data.x_label, plot_x + plot_w / 2, xtick_y - ch - pad, 0, false, kTextRgb, white);

  // y ticks
  const int ystride =
      std::max(1, (ch + pad + std::max(1, cell_h_min) - 1) / std::max(1, cell_h_min));
  for (const std::size_t j : tickIndices(ny, static_cast<std::size_t>(ystride))) {
    const int yc = (cellEdge(plot_y, plot_h, ny, j) + cellEdge(plot_y, plot_h, ny, j + 1)) / 2;
    canvas.rect(plot_x - pad / 2 - 1, yc, pad / 2, 1, black);
    canvas.text(yt[j], plot_x - pad, yc, +1, false, kTextRgb, white);
  }
  // y-axis label above the y ticks (bitmap text cannot be rotated)
  const int label_y = plot_y + plot_h + pad + ch / 2 + 1;
  canvas.text(data.y_label, std::max(pad, plot_x - ytick_w), label_y, -1, false, kTextRgb, white);

  // title, in the normal font when the big one does not fit
  const bool big_title = canvas.textWidth(data.title, true) + 2 * pad <= options.width;
  canvas.text(data.title, options.width / 2, options.height - pad - chb / 2, 0, big_title, kTextRgb,
              white);

  // colour bar: vertical strips from the minimum (bottom) to the maximum (top), a grey
  // "failed" swatch below it when some points are missing
  if (options.colorbar) {
    const int bx = plot_x + plot_w + 3 * pad;
    const int swatch_h = missing > 0 ? ch + pad : 0;
    const int by = plot_y + (missing > 0 ? swatch_h + 2 * pad : 0);
    const int bh = plot_y + plot_h - by;
    canvas.rect(bx - 1, by - 1, bar_w + 2, bh + 2, black);
    if (any_finite) {
      for (int r = 0; r < bh; ++r) {
        float rgb[3];
        heatmapColor(bh > 1 ? static_cast<double>(r) / (bh - 1) : 0.5, rgb);
        canvas.rect(bx, by + r, bar_w, 1, rgb);
      }
      for (std::size_t k = 0; k < bar_text.size(); ++k) {
        const int yk = bar_text.size() > 1
                           ? by + static_cast<int>(std::lround(static_cast<double>(bh - 1) * k /
                                                               (bar_text.size() - 1)))
                           : by + bh / 2;
        canvas.rect(bx + bar_w, yk, pad / 2, 1, black);
        canvas.text(bar_text[k], bx + bar_w + pad, yk, -1, false, kTextRgb, white);
      }
    } else {
      canvas.rect(bx, by, bar_w, bh, white);
    }
    if (missing > 0) {
      canvas.rect(bx - 1, plot_y - 1, bar_w + 2, swatch_h + 2, black);
      canvas.rect(bx, plot_y, bar_w, swatch_h, kMissingRgb);
      canvas.text(missing_text, bx + bar_w + pad, plot_y + swatch_h / 2, -1, false, kTextRgb,
                  white);
    }
    const std::string unit = data.unit.empty() ? "" : "[" + data.unit + "]";
    canvas.text(unit, bx, label_y, -1, false, kTextRgb, white);
  }

  canvas.savePng(png_path);
}

}  // namespace rcmsim::render
