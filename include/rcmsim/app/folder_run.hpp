// One run into its output folder, with its figures and video: what `rcmsim run` does after its
// arguments, and what the Python API's run(out=...) does.
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "rcmsim/app/scenario_input.hpp"
#include "rcmsim/run/runner.hpp"

namespace rcmsim::app {

/// How a folder run goes, beyond its scenario.
struct FolderRunOptions {
  std::string out_dir;          ///< the run folder (docs/outputs.md)
  bool video{false};            ///< write video.mp4 (ffmpeg)
  bool plots{true};             ///< write the figures (gnuplot)
  std::optional<double> max_time;  ///< s, end the run earlier than `duration`
  long long max_steps{run::kDefaultMaxControlSteps};  ///< the step budget
  double max_csv_bytes{kDefaultMaxCsvBytes};  ///< the timeseries.csv budget (checkCsvBudget)
  bool progress{false};         ///< the progress line on stderr
  const std::atomic<int>* stop{nullptr};  ///< non-zero ends the run ("interrupted")
  run::TimeseriesSink* rows{nullptr};     ///< the logged rows, besides timeseries.csv
  run::CommandSource* command{nullptr};   ///< commands from outside (a Python controller)
};

/// The folder or the video could not be set up: nothing was run (exit status 2).
class FolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Every check of a folder run that writes nothing: the step budget, the CSV budget, the folder
/// usable (not a file, not a device), gnuplot when plots are asked for, the video's settings, cameras, frame
/// budget and ffmpeg. Throws with a one-line message.
void checkFolderRun(run::Runner& runner, const FolderRunOptions& options);

/// One run into its folder, a step at a time (runToFolder() in steps, for a viewer's frame
/// loop): the constructor prepares the folder (an earlier run's outputs removed), starts the
/// video and the run (throws FolderError when the folder or the video cannot be set up);
/// advance() runs one control step (Runner::advance); finish() writes the figures,
/// metrics.json, report.html and scenario.yaml and returns the metrics (std::runtime_error when
/// a result file failed). Destroyed without finish(), it drops the run (Runner::abandon: no
/// timeseries.csv, the temporary file removed) and closes the video.
class FolderRun {
 public:
  FolderRun(run::Runner& runner, const FolderRunOptions& options);
  ~FolderRun();
  FolderRun(const FolderRun&) = delete;
  FolderRun& operator=(const FolderRun&) = delete;
  bool advance();
  run::RunMetrics finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Runs `runner` into options.out_dir: prepares the folder (an earlier run's outputs removed),
/// streams timeseries.csv and the video, then writes the figures, metrics.json, report.html and
/// scenario.yaml. Returns the metrics (an output that failed during the run is its abort
/// reason). Throws FolderError when the folder or the video cannot be set up, and
/// std::runtime_error when the run or a result file failed.
run::RunMetrics runToFolder(run::Runner& runner, const FolderRunOptions& options);

}  // namespace rcmsim::app
