// The figures of one run (errors, path, force) and of a comparison of runs, drawn by gnuplot.
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "rcmsim/plot/gnuplot.hpp"

namespace rcmsim::plot {

/// The signals of one run that its figures show (decimated by the collector), SI units.
struct RunSeries {
  std::vector<double> t_s;                    ///< s, increasing
  std::vector<double> rcm_error_m;            ///< m, incision point to shaft axis
  std::vector<double> task_error_m;           ///< m, |TR| in the approach, path error after
  std::vector<double> trocar_force_n;         ///< N (NaN in kinematic mode)
  std::vector<double> trocar_displacement_m;  ///< m (NaN in kinematic mode)
  std::vector<Eigen::Vector3d> p_WT;          ///< m, tool tip in the world
  std::vector<double> clearance_m;            ///< m, the arm to patient and table (NaN: none)
  double t_switch_s{-1.0};                    ///< s, first insertion step (< 0: never)
  /// Index of the first insertion sample (size() when there is none).
  std::size_t insertionBegin() const;
};

/// `<stem>.png/.svg/.gp` in dir: (a) the whole run, RCM error and task error (|TR| in the
/// approach, path error in the insertion) on a log axis in um, the phase switch marked; (b) the
/// insertion alone. One panel when the run never reached the insertion. Throws PlotError.
void writeErrorFigure(const std::string& dir, const RunSeries& run, const std::string& stem = "errors",
                      const FigureSize& size = {1200, 500});

/// `<stem>.*`: the reference path against the tip in the insertion, in mm from origin_W (the
/// incision point), in the x-z and y-z planes of the world with equal axis scales, and in 3D
/// with equal scales. Throws PlotError on empty or non-finite points.
void writePathFigure(const std::string& dir, const std::vector<Eigen::Vector3d>& ref_points_W,
                     const RunSeries& run, const Eigen::Vector3d& origin_W,
                     const std::string& stem = "path", const FigureSize& size = {1500, 500});

/// `<stem>.*`: the trocar force (N) and the trocar's displacement from its anchor (um) over
/// time, the phase switch marked. Throws PlotError when no force was measured (kinematic).
/// `<stem>.*`: the arm's clearance to the patient and the table (mm) over time, the phase switch
/// marked. Throws PlotError when none was measured (no patient).
void writeClearanceFigure(const std::string& dir, const RunSeries& run,
                          const std::string& stem = "clearance", const FigureSize& size = {1200, 400});
void writeForceFigure(const std::string& dir, const RunSeries& run, const std::string& stem = "force",
                      const FigureSize& size = {1200, 600});

/// `<stem>.*`: (a) the RCM error and (b) the path error over each run's insertion, log axes in
/// um, one curve per named run (1 to 8). A run that never reached the insertion has no curve.
void writeCompareFigure(const std::string& dir,
                        const std::vector<std::pair<std::string, const RunSeries*>>& runs,
                        const std::string& stem = "compare_errors", const FigureSize& size = {1200, 500});

}  // namespace rcmsim::plot
