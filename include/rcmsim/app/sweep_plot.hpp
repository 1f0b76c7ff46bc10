// Heatmaps of sweep.csv metrics over two swept parameters (`rcmsim sweep-plot`).
#pragma once

#include <string>
#include <vector>

#include "rcmsim/app/commands.hpp"
#include "rcmsim/plot/heatmap_figure.hpp"

namespace rcmsim::app {

/// The contents of a sweep CSV: leading '#' comment lines dropped, quoted fields unquoted.
struct SweepTable {
  std::vector<std::string> columns;            ///< header fields
  std::vector<std::string> axes;               ///< swept keys: the columns between point and status
  std::vector<std::vector<std::string>> rows;  ///< one per point, columns.size() fields each
  /// Index of a column; throws std::runtime_error listing the columns when it is absent.
  std::size_t column(const std::string& name) const;
};

/// Reads a sweep CSV as written by `rcmsim sweep` or `sweep-merge`. Throws std::runtime_error
/// naming the file and line on a missing header, an unterminated quote or a row whose field
/// count differs from the header's.
SweepTable readSweepCsv(const std::string& path);

/// Builds the heatmap of `metric` over the columns x_key (x) and y_key (y): the distinct
/// values of each key become the cells, sorted numerically when every value is a number
/// (else in order of appearance). Points with status 0 or 4 (expect failed) are drawn; points
/// with any other status (bad input, aborted run) or an empty metric are NaN (grey), and so
/// are the insertion statistics (rcm_error_*, path_error_*) of a run that never reached the
/// insertion phase (approach_duration_s and path_progress both 0: its statistics are empty and
/// written as 0). Values
/// are multiplied by `scale` (e.g. 1e6 for m -> um). Throws std::runtime_error when a column
/// is absent, a metric value is not a number, or two rows fall on the same cell (the sweep has
/// more axes than x and y).
plot::HeatmapData sweepHeatmapData(const SweepTable& table, const std::string& metric,
                                     const std::string& x_key, const std::string& y_key,
                                     double scale = 1.0);

/// How a metric is shown: factor from its CSV unit (given by the column's suffix) and the
/// unit text; "_m" columns are shown in um, "_n" in N, "_s" in s, others as they are.
struct MetricUnit {
  double scale{1.0};  ///< CSV value * scale = value shown
  std::string unit;   ///< e.g. "um"; empty when the column has no unit suffix
};
/// Returns the display unit of a sweep metric column.
MetricUnit metricUnit(const std::string& metric);

/// How `rcmsim sweep-plot` draws a sweep CSV.
struct SweepPlotOptions {
  std::string x_key;  ///< column for x; empty: the sweep's first axis
  std::string y_key;  ///< column for y; empty: the sweep's second axis
  int log_scale{-1};  ///< 1 log10 colours, 0 linear, -1 log when all values > 0 span >= 100x
  int width{0};       ///< px; 0: 1000, or more for grids wider than about 300 cells
  int height{0};      ///< px; 0: 800, or more for grids taller than about 270 cells
};

/// Writes the heatmap of `metric` from a sweep CSV to png_path (a sweep with other than 2 axes
/// needs both x_key and y_key). Throws std::runtime_error or plot::PlotError with a
/// one-line message naming the file.
void writeSweepHeatmap(const std::string& csv_path, const std::string& metric,
                       const std::string& png_path, const SweepPlotOptions& options = {});

/// The metrics drawn automatically after a 2-axis `rcmsim sweep` into DIR/heatmap_<metric>.png.
const std::vector<std::string>& defaultSweepHeatmapMetrics();

}  // namespace rcmsim::app
