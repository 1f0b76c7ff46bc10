// Figures drawn by gnuplot (a Debian package, driven like ffmpeg): each figure is a
// self-contained gnuplot script, kept beside its PNG and SVG, that a user can edit and re-run.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace rcmsim::plot {

/// A figure could not be drawn: gnuplot missing or failing, bad data, a failed write.
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Size of a figure, in pixels for the PNG (the SVG gets the same size in points).
struct FigureSize {
  int width{1200};   ///< px, in [300, 4096]
  int height{500};   ///< px, in [200, 4096]
};

/// Returns the gnuplot executable found in PATH; throws PlotError naming the package
/// (gnuplot-nox) when there is none.
std::string findGnuplot();

/// One column-oriented gnuplot data block: `$name << EOD` ... `EOD`, one row per index, values
/// printed with 9 significant digits; NaN is written as NaN (gnuplot skips it).
std::string dataBlock(const std::string& name, const std::vector<std::vector<double>>& columns);

/// Quotes a text for a gnuplot string literal ("..." with \ and " escaped).
std::string quoted(const std::string& text);

/// Writes `<dir>/<stem>.gp`: a header comment, `body_data` (data blocks), and a loop that draws
/// `body_plot` once with the pngcairo terminal into <stem>.png and once with the svg terminal
/// into <stem>.svg (relative names: the script runs in `dir`). Then runs gnuplot on it in `dir`
/// and checks that both files were written. Throws PlotError with gnuplot's first error line.
void drawFigure(const std::string& dir, const std::string& stem, const std::string& title_comment,
                const std::string& body_data, const std::string& body_plot, const FigureSize& size);

/// Evenly thinned indices of [begin, end) to at most `max_points`, each bucket keeping its
/// largest `y` (so that error peaks survive). Returns the kept indices in order.
std::vector<std::size_t> thinKeepingPeaks(const std::vector<double>& y, std::size_t begin,
                                          std::size_t end, std::size_t max_points);

}  // namespace rcmsim::plot
