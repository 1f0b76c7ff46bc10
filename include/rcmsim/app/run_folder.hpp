// What one run writes into its folder (docs/outputs.md): the same files for `run` and for each
// method of `compare`.
#pragma once

#include <string>

#include "rcmsim/app/plot_collector.hpp"
#include "rcmsim/run/run_metrics.hpp"
#include "rcmsim/scenario/scenario.hpp"

namespace rcmsim::app {

/// A run's output folder. timeseries.csv (and video.mp4) stream into it during the run; the rest
/// is written here once the run has ended, each file under a temporary name and renamed when
/// complete.
class RunFolder {
 public:
  explicit RunFolder(std::string dir) : dir_(std::move(dir)) {}
  /// The folder.
  const std::string& path() const { return dir_; }
  /// Creates the folder and removes the outputs an earlier run left there (clearOwnedOutputs()),
  /// so that old and new files never mix. Throws std::runtime_error naming the folder.
  void prepare() const;
  /// Writes the figures of `plots` (errors, path and, `with_force`, force). Returns false, with
  /// a warning on stderr, when the run was too short to draw. Throws plot::PlotError.
  bool writeFigures(const PlotCollector& plots, const scenario::Scenario& s) const;
  /// Writes metrics.json and report.html of `m` (when the run ran, `m` not null) and
  /// scenario.yaml, the scenario as loaded.
  void writeResults(const scenario::Scenario& s, const run::RunMetrics* m) const;

 private:
  std::string dir_;
};

}  // namespace rcmsim::app
