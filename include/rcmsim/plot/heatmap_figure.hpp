// Heatmaps of a value over a 2D parameter grid (sweeps; the paper's Fig. 6 studies), by gnuplot.
#pragma once

#include <string>
#include <vector>

#include "rcmsim/plot/gnuplot.hpp"

namespace rcmsim::plot {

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
  /// per cell (empty, or values' size): the point failed. A NaN cell of a point that did not
  /// fail has no value of the metric (a trocar force in kinematic mode): "n/a", not "failed"
  std::vector<bool> failed;
  std::vector<std::string> x_text;  ///< optional tick texts for x (empty: x formatted %.4g)
  std::vector<std::string> y_text;  ///< optional tick texts for y (empty: y formatted %.4g)
  std::string x_label;              ///< e.g. "control.beta [1/s]"
  std::string y_label;              ///< e.g. "control.v_tissue [m/s]"
  std::string title;                ///< drawn above the grid
  std::string unit;                 ///< unit of the values, e.g. "um" (shown on the colour bar)
};

/// Size and colour scaling of a heatmap.
struct HeatmapOptions {
  int width{1000};         ///< px, in [300, 4096]
  int height{800};         ///< px, in [200, 4096]
  bool log_scale{false};   ///< logarithmic colours; finite values must then be > 0
  bool cell_values{true};  ///< print each value in its cell when there are at most 12 x 12
};

/// Writes `<stem>.png`, `<stem>.svg` and `<stem>.gp` in dir: one cell per grid point coloured
/// from dark purple (minimum) to yellow (maximum, a viridis-like map), grey cells for NaN
/// ("failed"), the axis values as tick labels, axis labels, the title and a colour bar in
/// `unit`. Throws PlotError with a one-line message on empty axes, a values size other than
/// x.size() * y.size(), tick-text sizes that do not match their axis, infinite values,
/// non-positive values with log_scale, a size out of range or a failed draw.
void writeHeatmapFigure(const std::string& dir, const std::string& stem, const HeatmapData& data,
                        const HeatmapOptions& options = {});

}  // namespace rcmsim::plot
