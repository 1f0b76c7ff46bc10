#include "rcmsim/app/sweep_plot.hpp"

#include "rcmsim/app/scenario_input.hpp"

#include "rcmsim/app/csv_record.hpp"
#include "rcmsim/io/input_file.hpp"

#include <sstream>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>

#include "rcmsim/app/arg_parser.hpp"
#include "rcmsim/app/commands.hpp"
#include "rcmsim/plot/heatmap_figure.hpp"
#include <filesystem>
#include "rcmsim/run/exit_code.hpp"

namespace rcmsim::app {
namespace {

bool parseNumber(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

// the distinct values of one column as heatmap cells: numeric and sorted, or in order of
// appearance with the texts as tick labels
struct AxisCells {
  std::vector<double> values;
  std::vector<std::string> texts;  // empty when numeric
  std::map<std::string, std::size_t> index;
};

AxisCells axisCells(const SweepTable& t, std::size_t col) {
  std::vector<std::string> distinct;
  std::map<std::string, bool> seen;
  for (const auto& r : t.rows) {
    if (seen.emplace(r[col], true).second) distinct.push_back(r[col]);
  }
  AxisCells a;
  std::vector<std::pair<double, std::string>> numeric;
  bool all_numeric = true;
  for (const auto& s : distinct) {
    double v = 0.0;
    if (!parseNumber(s, v) || !std::isfinite(v)) {
      all_numeric = false;
      break;
    }
    numeric.emplace_back(v, s);
  }
  if (all_numeric) {
    std::stable_sort(numeric.begin(), numeric.end(),
                     [](const auto& l, const auto& r) { return l.first < r.first; });
    for (const auto& [v, s] : numeric) {
      a.index[s] = a.values.size();
      a.values.push_back(v);
    }
  } else {
    for (const auto& s : distinct) {
      a.index[s] = a.values.size();
      a.values.push_back(static_cast<double>(a.values.size()));
      a.texts.push_back(s);
    }
  }
  return a;
}

// a run whose approach never ended has no insertion statistics: the reached_insertion column
// says so (files of older versions: approach_duration_s and path_progress both 0)
bool neverInserted(const SweepTable& t, const std::vector<std::string>& row) {
  const auto r = std::find(t.columns.begin(), t.columns.end(), "reached_insertion");
  if (r != t.columns.end()) return row[static_cast<std::size_t>(r - t.columns.begin())] == "false";
  const auto a = std::find(t.columns.begin(), t.columns.end(), "approach_duration_s");
  const auto p = std::find(t.columns.begin(), t.columns.end(), "path_progress");
  if (a == t.columns.end() || p == t.columns.end()) return false;
  double approach = 1.0, progress = 1.0;
  const bool ok = parseNumber(row[static_cast<std::size_t>(a - t.columns.begin())], approach) &&
                  parseNumber(row[static_cast<std::size_t>(p - t.columns.begin())], progress);
  return ok && approach == 0.0 && progress == 0.0;
}

std::string axisKeyOr(const SweepTable& t, const std::string& key, std::size_t which,
                      const std::string& option) {
  if (!key.empty()) return key;
  if (t.axes.size() != 2) {
    throw std::runtime_error("the sweep has " + std::to_string(t.axes.size()) +
                             " axes: give both --x and --y (" + option + " is missing)");
  }
  return t.axes[which];
}

}  // namespace

std::size_t SweepTable::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it != columns.end()) return static_cast<std::size_t>(it - columns.begin());
  std::string list;
  for (const auto& c : columns) list += (list.empty() ? "" : ", ") + c;
  throw std::runtime_error("no column '" + name + "' (columns: " + list + ")");
}

SweepTable readSweepCsv(const std::string& path) {
  std::istringstream in(io::readInputFile(path, io::kMaxSweepCsvBytes));
  SweepTable t;
  std::string line;
  std::vector<std::string> fields;
  int line_no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!header && line.rfind('#', 0) == 0) continue;
    if (line.empty() || line == "\r") continue;
    if (!splitCsvRecord(line, fields)) {
      throw std::runtime_error(path + ": line " + std::to_string(line_no) + ": unterminated quote");
    }
    if (!header) {
      t.columns = fields;
      header = true;
      continue;
    }
    if (fields.size() != t.columns.size()) {
      throw std::runtime_error(path + ": line " + std::to_string(line_no) + ": expected " +
                               std::to_string(t.columns.size()) + " fields, got " +
                               std::to_string(fields.size()));
    }
    t.rows.push_back(fields);
  }
  if (!header) throw std::runtime_error(path + ": no header line (empty file?)");
  const auto status = std::find(t.columns.begin(), t.columns.end(), "status");
  if (t.columns.front() != "point" || status == t.columns.end()) {
    throw std::runtime_error(
        path + ": not an rcmsim sweep CSV (expected a header 'point,<keys>,status,...')");
  }
  t.axes.assign(t.columns.begin() + 1, status);
  return t;
}

plot::HeatmapData sweepHeatmapData(const SweepTable& t, const std::string& metric,
                                     const std::string& x_key, const std::string& y_key,
                                     double scale) {
  if (x_key == y_key) throw std::runtime_error("x and y are the same column '" + x_key + "'");
  const std::size_t cx = t.column(x_key);
  const std::size_t cy = t.column(y_key);
  const std::size_t cm = t.column(metric);
  const std::size_t cs = t.column("status");
  if (t.rows.empty()) throw std::runtime_error("the sweep CSV has no points");
  const bool insertion_stat =
      metric.rfind("rcm_error_", 0) == 0 || metric.rfind("path_error_", 0) == 0;
  const AxisCells ax = axisCells(t, cx);
  const AxisCells ay = axisCells(t, cy);

  plot::HeatmapData d;
  d.x = ax.values;
  d.y = ay.values;
  d.x_text = ax.texts;
  d.y_text = ay.texts;
  d.x_label = x_key;
  d.y_label = y_key;
  d.values.assign(d.x.size() * d.y.size(), std::numeric_limits<double>::quiet_NaN());
  d.failed.assign(d.values.size(), true);  // a cell no row fills stays "failed"
  std::vector<std::string> owner(d.values.size());
  for (const auto& r : t.rows) {
    const std::size_t k = ay.index.at(r[cy]) * d.x.size() + ax.index.at(r[cx]);
    if (!owner[k].empty()) {
      throw std::runtime_error("points " + owner[k] + " and " + r[0] + " both have " + x_key + "=" +
                               r[cx] + ", " + y_key + "=" + r[cy] +
                               " (the sweep has more axes than x and y)");
    }
    owner[k] = r[0];
    const std::string& status = r[cs];
    if (status != "0" && status != "4") continue;  // bad input or aborted: grey, "failed"
    d.failed[k] = false;  // it ran: a missing value is "n/a" (no trocar, no insertion)
    if (r[cm].empty()) continue;
    if (insertion_stat && neverInserted(t, r)) continue;
    double v = 0.0;
    if (!parseNumber(r[cm], v)) {
      throw std::runtime_error("point " + r[0] + ": " + metric + " '" + r[cm] +
                               "' is not a number");
    }
    d.values[k] = v * scale;
  }
  return d;
}

MetricUnit metricUnit(const std::string& metric) {
  const auto ends = [&](const char* s) {
    const std::string suffix = s;
    return metric.size() > suffix.size() &&
           metric.compare(metric.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends("_m")) return {1e6, "um"};
  if (ends("_n")) return {1.0, "N"};
  if (ends("_s")) return {1.0, "s"};
  return {};
}

void writeSweepHeatmap(const std::string& csv_path, const std::string& metric,
                       const std::string& png_path, const SweepPlotOptions& options) {
  const std::string& x_key = options.x_key;
  const std::string& y_key = options.y_key;
  const int log_scale = options.log_scale;
  const SweepTable t = readSweepCsv(csv_path);
  std::string x, y;
  try {
    x = axisKeyOr(t, x_key, 0, "--x");
    y = axisKeyOr(t, y_key, 1, "--y");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(csv_path + ": " + e.what());
  }
  const MetricUnit u = metricUnit(metric);
  plot::HeatmapData d;
  try {
    d = sweepHeatmapData(t, metric, x, y, u.scale);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(csv_path + ": " + e.what());
  }
  std::size_t drawn = 0;
  for (double v : d.values) drawn += std::isnan(v) ? 0 : 1;
  d.unit = u.unit;
  d.title = metric + (u.unit.empty() ? "" : " [" + u.unit + "]");

  // logarithmic colours when the values span two decades or more
  plot::HeatmapOptions opt;
  // at least 2 px per cell plus the margins, within the renderer's 4096 px limit
  opt.width = options.width > 0
                  ? options.width
                  : std::min(4096, std::max(1000, 2 * static_cast<int>(d.x.size()) + 400));
  opt.height = options.height > 0
                   ? options.height
                   : std::min(4096, std::max(800, 2 * static_cast<int>(d.y.size()) + 260));
  double lo = std::numeric_limits<double>::infinity();
  double hi = 0.0;
  bool positive = true;
  for (double v : d.values) {
    if (std::isnan(v)) continue;
    positive = positive && v > 0.0;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (log_scale == 1 && !positive) {
    throw std::runtime_error(metric + ": a log colour scale needs values > 0 (use --linear)");
  }
  opt.log_scale = log_scale == 1 || (log_scale < 0 && positive && drawn > 0 && hi >= 100.0 * lo);
  if (opt.log_scale) d.title += ", log colour scale";
  // FILE.png: FILE.svg and the gnuplot script FILE.gp beside it
  const std::filesystem::path out(png_path);
  if (out.extension() != ".png") throw std::runtime_error(png_path + ": the heatmap's name must end in .png");
  const std::string dir = out.has_parent_path() ? out.parent_path().string() : std::string(".");
  plot::writeHeatmapFigure(dir, out.stem().string(), d, opt);
}

const std::vector<std::string>& defaultSweepHeatmapMetrics() {
  static const std::vector<std::string> metrics{"path_error_std_m", "rcm_error_max_m"};
  return metrics;
}

int sweepPlotCommand(const Args& raw) {
  ParsedArgs a;
  SweepPlotOptions o;
  std::string out;
  try {
    a = parseCommandArgs("sweep-plot", raw);
    if (a.positional.size() != 1) throw UsageError("sweep-plot needs exactly one SWEEP.csv");
    if (a.value("--metric").empty()) throw UsageError("sweep-plot needs --metric COLUMN");
    if (a.value("--out").empty()) throw UsageError("sweep-plot needs --out FILE.png");
    out = checkOutputFile(a.value("--out"), "--out");  // a link's target gets the figure
    if (a.has("--log") && a.has("--linear"))
      throw UsageError("sweep-plot: --log and --linear exclude each other");
    o.x_key = a.value("--x");
    o.y_key = a.value("--y");
    o.log_scale = a.has("--log") ? 1 : a.has("--linear") ? 0 : -1;
    // out-of-range option values are a bad command line (exit 1), as everywhere
    const auto pixels = [&](const char* option, long long lo) {
      const long long v = parsePositiveInt(a.value(option), option);
      if (v < lo || v > 4096) {
        throw UsageError(std::string(option) + ": " + a.value(option) + " must be in [" +
                         std::to_string(lo) + ", 4096] px");
      }
      return static_cast<int>(v);
    };
    if (!a.value("--width").empty()) o.width = pixels("--width", 300);
    if (!a.value("--height").empty()) o.height = pixels("--height", 200);
  } catch (const UsageError& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kUsage);
  } catch (const std::runtime_error& e) {  // the output's folder: bad input
    printError(e.what());
    return run::toInt(run::ExitCode::kBadInput);
  }
  try {
    writeSweepHeatmap(a.positional[0], a.value("--metric"), out, o);
    std::printf("sweep-plot: %s -> %s\n", a.value("--metric").c_str(), a.value("--out").c_str());
    return 0;
  } catch (const std::exception& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kBadInput);
  }
}

}  // namespace rcmsim::app
