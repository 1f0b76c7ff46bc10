// PNG heatmaps of a value over a 2D parameter grid (the paper's Fig. 6 studies).
#pragma once

#include <string>
#include <vector>

namespace rcmsim::render {

/// A value sampled on a 2D grid of parameter values.
///
/// The cells are categorical: column i shows x[i], row j shows y[j], in the order given (a
/// log-spaced axis is simply a list of values). `values` is row-major with row 0 at the
/// bottom: the value at (x[i], y[j]) is values[j * x.size() + i]. NaN marks a failed or missing
/// point and is drawn in grey.
struct HeatmapData {
  std::vector<double> x;            ///< axis 1 (columns, left to right), in x_label's unit
  std::vector<double> y;            ///< axis 2 (rows, bottom to top), in y_label's unit
  std::vector<double> values;       ///< y.size() * x.size() values, row-major; NaN = missing
  std::vector<std::string> x_text;  ///< optional tick texts for x (empty: x formatted %.4g)
  std::vector<std::string> y_text;  ///< optional tick texts for y (empty: y formatted %.4g)
  std::string x_label;              ///< e.g. "control.beta [1/s]"
  std::string y_label;              ///< e.g. "control.v_tissue [m/s]"
  std::string title;                ///< drawn above the grid
  std::string unit;                 ///< unit of the values, e.g. "um" (shown on the colour bar)
};

/// Size and colour scaling of a heatmap PNG.
struct HeatmapOptions {
  int width{1000};         ///< px, in [300, 4096]
  int height{800};         ///< px, in [200, 4096]
  bool log_scale{false};   ///< colour by log10(value); finite values must then be > 0
  bool colorbar{true};     ///< draw the colour bar (with min/max tick labels) on the right
  bool cell_values{true};  ///< print each value in its cell when the cells are large enough
};

/// Writes a heatmap of `data` to a PNG file: one cell per grid point coloured with a
/// perceptually uniform dark-purple (minimum) to yellow (maximum) map scaled to the finite
/// values, grey cells for NaN, x/y tick labels from the axis values, axis labels, the title
/// and a colour bar labelled from minimum to maximum in `unit`. Throws RenderError with a
/// one-line message on empty axes, a values size other than x.size() * y.size(), tick-text
/// sizes that do not match their axis, infinite values, non-positive values with log_scale,
/// a size out of range or a failed write.
void writeHeatmap(const std::string& png_path, const HeatmapData& data,
                  const HeatmapOptions& options = {});

/// Returns the colour-map colour (RGB in [0, 1]) for t in [0, 1] (clamped): t = 0 is the
/// colour of the minimum, t = 1 the colour of the maximum.
void heatmapColor(double t, float rgb[3]);

}  // namespace rcmsim::render
