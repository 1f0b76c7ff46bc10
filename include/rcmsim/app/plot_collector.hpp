// Collects a decimated copy of a run's signals for the PNG plots, in bounded memory.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rcmsim/run/runner.hpp"

namespace rcmsim::app {

/// A StepObserver that keeps every `stride`-th sample of time, RCM error, path error and tip
/// position (stride chosen from the expected step count so that at most about max_samples are
/// kept), plus the time of the approach-to-insertion switch.
class PlotCollector : public run::StepObserver {
 public:
  /// Expects about `expected_steps` steps and keeps at most about `max_samples` of them.
  PlotCollector(long long expected_steps, long long max_samples = 20000);
  void onStep(const run::StepSample& s) override;

  std::vector<double> t_s;             ///< s
  std::vector<double> rcm_error_m;     ///< m
  std::vector<double> path_error_m;    ///< m; in the approach: second-task error |TR|
  std::vector<Eigen::Vector3d> p_WT;   ///< m, tool tip in the world
  double t_switch_s{-1.0};             ///< s, first insertion step (-1: never)

 private:
  long long stride_{1};
  long long k_{0};
};

}  // namespace rcmsim::app
