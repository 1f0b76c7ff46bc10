#include "rcmsim/app/plot_collector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rcmsim::app {

PlotCollector::PlotCollector(long long expected_steps, long long max_samples) {
  stride_ = std::max<long long>(1, (expected_steps + max_samples - 1) / std::max<long long>(1, max_samples));
  const auto n = static_cast<std::size_t>(expected_steps / stride_ + 2);
  series.t_s.reserve(n);
  series.rcm_error_m.reserve(n);
  series.task_error_m.reserve(n);
  series.trocar_force_n.reserve(n);
  series.trocar_displacement_m.reserve(n);
  series.p_WT.reserve(n);
  series.clearance_m.reserve(n);
}

void PlotCollector::onStep(const run::StepSample& s) {
  if (s.stopping) return;  // the figures end at the abort
  const bool insertion = s.phase() != control::Phase::Approach;
  if (insertion && series.t_switch_s < 0.0) series.t_switch_s = s.t_s;
  if (k_++ % stride_ != 0) return;
  series.t_s.push_back(s.t_s);
  series.rcm_error_m.push_back(s.truth.rcm_error_m);
  // in the approach the second task is the tip-to-incision error |TR| (the paper's Fig. 5a)
  series.task_error_m.push_back(insertion ? s.truth.path_error_m : s.truth.tip_to_incision_m);
  series.trocar_force_n.push_back(s.truth.trocar_force_n);
  series.trocar_displacement_m.push_back(s.truth.trocar_displacement_m);
  series.p_WT.push_back(s.truth.p_WT);
  series.clearance_m.push_back(s.truth.clearance != nullptr ? s.truth.clearance->distance_m
                                                            : std::numeric_limits<double>::quiet_NaN());
}

bool writeRunFigures(const std::string& dir, const PlotCollector& c,
                     const std::vector<Eigen::Vector3d>& path_W, const Eigen::Vector3d& origin_W,
                     bool with_force) {
  if (c.series.t_s.size() < 2) return false;
  plot::writeErrorFigure(dir, c.series);
  plot::writePathFigure(dir, path_W, c.series, origin_W);
  if (with_force) plot::writeForceFigure(dir, c.series);
  const auto& cl = c.series.clearance_m;
  if (std::any_of(cl.begin(), cl.end(), [](double v) { return std::isfinite(v); })) {
    plot::writeClearanceFigure(dir, c.series);
  }
  return true;
}

}  // namespace rcmsim::app
