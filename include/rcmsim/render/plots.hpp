// PNG plots of a run: errors over time and the tool-tip path against the reference.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace rcmsim::render {

/// Size and scale of a PNG plot.
struct PlotOptions {
  int width{1000};    ///< px, in [200, 4096]
  int height{500};    ///< px, in [100, 4096]
  bool log_y{false};  ///< error plot only: plot log10(error / um) instead of um
};

/// Writes errors.png-style plot: RCM error and path error (um) against time (s), in two
/// panels like the paper's Fig. 5, (a) approach (t < t_switch_s) and (b) insertion
/// (t >= t_switch_s), with the switch drawn as a vertical line. When t_switch_s is NaN or
/// outside the samples, one panel shows the whole run. Series are decimated to 1000 points per
/// panel. Throws RenderError on empty or mismatched inputs, non-finite values or a failed write.
void writeErrorPlot(const std::string& png_path, const std::vector<double>& t_s,
                    const std::vector<double>& rcm_error_m, const std::vector<double>& path_error_m,
                    double t_switch_s, const PlotOptions& options = {});

/// One run's error series for writeCompareErrorPlot().
struct ErrorSeries {
  std::string name;                  ///< legend label (e.g. the controller method)
  std::vector<double> t_s;           ///< s, increasing
  std::vector<double> rcm_error_m;   ///< m
  std::vector<double> path_error_m;  ///< m
  double t_switch_s{-1.0};           ///< s, first insertion sample (< 0: never)
};

/// Writes compare_errors.png: (a) the RCM error and (b) the path error over the insertion phase
/// (t >= each run's t_switch_s), log10 of um, one curve per run (at most 8). A run that never
/// reached the insertion has no curve. Throws RenderError on bad inputs or a failed write.
void writeCompareErrorPlot(const std::string& png_path, const std::vector<ErrorSeries>& runs,
                           const PlotOptions& options = {});

/// Writes path.png-style plot: reference path (blue) and actual tool-tip trajectory (black) in
/// two projections of the world frame, x-z (left) and y-z (right), in mm relative to origin_W
/// (e.g. the incision point), with equal scales on both axes, like the paper's Fig. 4b.
/// Throws RenderError on empty inputs, non-finite values or a failed write.
void writePathPlot(const std::string& png_path, const std::vector<Eigen::Vector3d>& ref_points_W,
                   const std::vector<Eigen::Vector3d>& tip_points_W,
                   const Eigen::Vector3d& origin_W = Eigen::Vector3d::Zero(),
                   const PlotOptions& options = {});

}  // namespace rcmsim::render
