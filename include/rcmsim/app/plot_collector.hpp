// Collects a decimated copy of a run's signals for the PNG plots, in bounded memory.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rcmsim/plot/run_figures.hpp"
#include "rcmsim/run/runner.hpp"

namespace rcmsim::app {

/// A StepObserver that keeps every `stride`-th sample of time, RCM error, task error (|TR| in
/// the approach, path error after), trocar force and displacement, and tip position (stride
/// chosen from the expected step count so that at most about max_samples are kept), plus the
/// time of the approach-to-insertion switch, as the figures' plot::RunSeries.
class PlotCollector : public run::StepObserver {
 public:
  /// Expects about `expected_steps` steps and keeps at most about `max_samples` of them.
  PlotCollector(long long expected_steps, long long max_samples = 20000);
  void onStep(const run::StepSample& s) override;

  plot::RunSeries series;  ///< what the figures draw

 private:
  long long stride_{1};
  long long k_{0};
};

/// Writes a run's figures into dir from what `c` collected: errors.*, path.* and, with
/// `with_force` (dynamic mode), force.* (each .png, .svg and its gnuplot script .gp). Returns
/// false, drawing nothing, when fewer than 2 samples were collected. Throws plot::PlotError.
bool writeRunFigures(const std::string& dir, const PlotCollector& c,
                     const std::vector<Eigen::Vector3d>& path_W, const Eigen::Vector3d& origin_W,
                     bool with_force);

}  // namespace rcmsim::app
