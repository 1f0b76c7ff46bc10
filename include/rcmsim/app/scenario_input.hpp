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

/// Removes the files a run writes (metrics.json, timeseries.csv, errors.png, path.png,
/// video.mp4) from `dir`, so that a folder used before never mixes old outputs with new ones;
/// other files are left alone. Throws std::runtime_error when one cannot be removed.
void clearOwnedOutputs(const std::string& dir);

}  // namespace rcmsim::app
