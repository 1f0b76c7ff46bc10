// Loading a scenario from the command line, and checking an output folder before a run.
#pragma once

#include <string>
#include <vector>

#include "rcmsim/scenario/scenario.hpp"

namespace rcmsim::app {

/// Loads SCENARIO with `--param KEY=VALUE` overrides; throws scenario::ScenarioError.
scenario::Scenario loadScenarioArgs(const std::string& path, const std::vector<std::string>& params);

/// Throws std::runtime_error (one line naming the folder) when `dir` exists but is not a
/// writable folder, or when it does not exist and its nearest existing ancestor is not a
/// writable folder. Creates nothing.
void checkOutputFolderUsable(const std::string& dir);

/// The output FILE of `option` (--out, --junit) under the one output rule
/// (run::resolveOutputFile, docs/outputs.md), checked before any work starts: returns the path
/// to write (a symbolic link's target); throws UsageError (exit 1) naming the option when the
/// path is a folder, a device, a pipe or a socket, and std::runtime_error (exit 2) when its
/// folder does not exist or is not writable.
std::string checkOutputFile(const std::string& path, const std::string& option);

/// The most pixels a video may hold, frames x width x height (x 2 side by side): 2e10, about
/// five minutes of 1920x1080 at 30 fps, or 20 GB of raw frames through the encoder.
constexpr double kMaxVideoPixels = 2e10;

/// Throws scenario::ScenarioError naming output.fps when a video of the run up to t_end (s)
/// would hold more than kMaxVideoPixels (the message gives the frames, the size and the cap).
void checkVideoBudget(const scenario::Scenario& s, double t_end);

/// The largest timeseries.csv a run writes unless told otherwise (--max-csv-bytes): 2 GB.
constexpr double kDefaultMaxCsvBytes = 2e9;
/// bytes a timeseries.csv field is estimated at (checkCsvBudget): the shipped runs write 12.9 to
/// 15.6 a field (40 columns, measured 2026-12-18)
constexpr double kCsvBytesPerField = 17.0;

/// Throws scenario::ScenarioError naming output.log_every when the timeseries.csv of a run of
/// a `dof`-joint arm up to t_end (s) would hold more than `max_bytes`, estimated at
/// kCsvBytesPerField bytes a field of TimeseriesWriter::columnCount(dof) columns; the message
/// gives the size, rows and columns.
void checkCsvBudget(const scenario::Scenario& s, double t_end, int dof, double max_bytes);

/// Removes the files a run writes (metrics.json, timeseries.csv, errors.png, path.png,
/// video.mp4) from `dir`, so that a folder used before never mixes old outputs with new ones;
/// other files are left alone. Throws std::runtime_error when one cannot be removed.
void clearOwnedOutputs(const std::string& dir);

}  // namespace rcmsim::app
