#include "rcmsim/plot/heatmap_figure.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace rcmsim::plot {
namespace {

std::string tics(const std::vector<double>& v, const std::vector<std::string>& text) {
  std::ostringstream os;
  os << "(";
  char buf[64];
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::string label = text.empty() ? "" : text[i];
    if (label.empty()) {
      std::snprintf(buf, sizeof buf, "%.4g", v[i]);
      label = buf;
    }
    os << (i ? ", " : "") << quoted(label) << " " << i;
  }
  os << ")";
  return os.str();
}

}  // namespace

void writeHeatmapFigure(const std::string& dir, const std::string& stem, const HeatmapData& d,
                        const HeatmapOptions& o) {
  const std::size_t nx = d.x.size(), ny = d.y.size();
  if (nx == 0 || ny == 0) throw PlotError("heatmap: both axes need at least one value");
  if (d.values.size() != nx * ny) {
    throw PlotError("heatmap: " + std::to_string(d.values.size()) + " values for a " +
                    std::to_string(nx) + " x " + std::to_string(ny) + " grid");
  }
  if ((!d.x_text.empty() && d.x_text.size() != nx) || (!d.y_text.empty() && d.y_text.size() != ny)) {
    throw PlotError("heatmap: tick texts do not match their axis");
  }
  std::size_t finite = 0;
  for (double v : d.values) {
    if (std::isinf(v)) throw PlotError("heatmap: a value is infinite");
    if (std::isnan(v)) continue;
    ++finite;
    if (o.log_scale && !(v > 0.0)) throw PlotError("heatmap: a log colour scale needs values > 0");
  }
  std::vector<std::vector<double>> cols(3);
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      cols[0].push_back(static_cast<double>(i));
      cols[1].push_back(static_cast<double>(j));
      cols[2].push_back(d.values[j * nx + i]);
    }
  }
  // gnuplot's image style wants a blank line after each row of the grid
  std::string block = dataBlock("grid", cols);
  {
    std::string spaced;
    std::istringstream in(block);
    std::string line;
    std::size_t row = 0;
    while (std::getline(in, line)) {
      spaced += line + "\n";
      if (line.rfind("$grid", 0) == 0 || line == "EOD") continue;
      if (++row % nx == 0) spaced += "\n";
    }
    block = spaced;
  }
  // the positions of the failed cells and of those without a value, for their labels (gnuplot
  // skips a NaN row in every plot)
  std::vector<std::vector<double>> failed(2), missing(2);
  for (std::size_t k = 0; k < d.values.size(); ++k) {
    if (!std::isnan(d.values[k])) continue;
    auto& cells = d.failed.empty() || d.failed[k] ? failed : missing;
    cells[0].push_back(static_cast<double>(k % nx));
    cells[1].push_back(static_cast<double>(k / nx));
  }
  if (!failed[0].empty()) block += dataBlock("failed", failed);
  if (!missing[0].empty()) block += dataBlock("missing", missing);
  std::ostringstream p;
  p << "  set title " << quoted(d.title) << " noenhanced\n"
    << "  set xlabel " << quoted(d.x_label) << " noenhanced\n  set ylabel " << quoted(d.y_label)
    << " noenhanced\n"
    << "  set cblabel " << quoted(d.unit) << " noenhanced\n"
    << "  set xrange [-0.5:" << nx - 0.5 << "]\n  set yrange [-0.5:" << ny - 0.5 << "]\n"
    << "  set xtics " << tics(d.x, d.x_text) << (nx > 12 ? " rotate by 60 right" : "") << "\n"
    << "  set ytics " << tics(d.y, d.y_text) << "\n"
    << "  set tics out nomirror\n"
    << "  set palette defined (0 \"#440154\", 0.25 \"#3b528b\", 0.5 \"#21918c\", 0.75 \"#5ec962\", 1 \"#fde725\")\n"
    << (o.log_scale ? "  set logscale cb\n  set format cb \"%.2g\"\n" : "  unset logscale cb\n")
    << "  set object 1 rectangle from graph 0, graph 0 to graph 1, graph 1 behind fc rgb \"#9a9a9a\" "
       "fillstyle solid noborder\n"
    << "  set style textbox opaque noborder\n";
  const bool labels = o.cell_values && nx <= 12 && ny <= 12;
  p << "  plot $grid using 1:2:3 with image pixels notitle";
  if (labels) {
    p << ", \\\n       $grid using 1:2:(sprintf(\"%.3g\", $3)) with labels boxed notitle";
    if (!failed[0].empty()) p << ", \\\n       $failed using 1:2:(\"failed\") with labels boxed notitle";
    if (!missing[0].empty()) p << ", \\\n       $missing using 1:2:(\"n/a\") with labels boxed notitle";
  }
  p << "\n  unset object 1\n";
  if (finite == 0) {
    p.str("");
    // no cell to colour: say why, in the words of the cells
    const std::string why = missing[0].empty() ? "every point failed"
                            : failed[0].empty() ? "no point has a value of it"
                                                : std::to_string(failed[0].size()) + " points failed, " +
                                                      std::to_string(missing[0].size()) +
                                                      " have no value of it";
    p << "  set title " << quoted(d.title + " (" + why + ")") << " noenhanced\n"
      << "  set xlabel " << quoted(d.x_label) << " noenhanced\n  set ylabel "
      << quoted(d.y_label) << " noenhanced\n"
      << "  set xrange [-0.5:" << nx - 0.5 << "]\n  set yrange [-0.5:" << ny - 0.5 << "]\n"
      << "  set xtics " << tics(d.x, d.x_text) << "\n  set ytics " << tics(d.y, d.y_text) << "\n"
      << "  set object 1 rectangle from graph 0, graph 0 to graph 1, graph 1 behind fc rgb \"#9a9a9a\" "
         "fillstyle solid noborder\n"
      << "  plot NaN notitle\n  unset object 1\n";
  }
  drawFigure(dir, stem, "rcmsim heatmap: " + d.title, block, p.str(), FigureSize{o.width, o.height});
}

}  // namespace rcmsim::plot
