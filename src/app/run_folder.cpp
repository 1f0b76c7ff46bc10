#include "rcmsim/app/run_folder.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "rcmsim/app/html_report.hpp"
#include "rcmsim/app/scenario_input.hpp"
#include "rcmsim/run/atomic_file.hpp"
#include "rcmsim/scenario/path_points.hpp"
#include "rcmsim/scenario/scenario_yaml.hpp"

namespace rcmsim::app {

void RunFolder::prepare() const {
  try {
    std::filesystem::create_directories(dir_);
    clearOwnedOutputs(dir_);
  } catch (const std::exception& e) {
    throw std::runtime_error(dir_ + ": cannot prepare the output folder (" + e.what() + ")");
  }
}

bool RunFolder::writeFigures(const PlotCollector& plots, const scenario::Scenario& s) const {
  // a run stopped after a step or two has nothing to plot: its metrics are still written
  if (writeRunFigures(dir_, plots, scenario::pathPointsWorld(s), s.trocar.position,
                      s.mode == scenario::Mode::kDynamic)) {
    return true;
  }
  std::fprintf(stderr, "rcmsim: warning: %s: the run ended after one step: no plots\n", dir_.c_str());
  return false;
}

void RunFolder::writeResults(const scenario::Scenario& s, const run::RunMetrics* m) const {
  if (m != nullptr) run::writeFileAtomically(dir_ + "/metrics.json", run::metricsToJson(*m));
  run::writeFileAtomically(dir_ + "/scenario.yaml", scenario::toYaml(s));
  if (m != nullptr) writeRunReport(dir_, s, *m);
}

}  // namespace rcmsim::app
