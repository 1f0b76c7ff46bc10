#include "rcmsim/app/scenario_input.hpp"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "rcmsim/scenario/scenario_loader.hpp"

namespace fs = std::filesystem;

namespace rcmsim::app {

scenario::Scenario loadScenarioArgs(const std::string& path, const std::vector<std::string>& params) {
  std::vector<scenario::ParamOverride> overrides;
  overrides.reserve(params.size());
  for (const auto& p : params) overrides.push_back(scenario::parseParamOverride(p));
  return scenario::loadScenario(path, overrides);
}

void checkOutputFolderUsable(const std::string& dir) {
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec);
  if (ec) throw std::runtime_error(dir + ": not a usable output folder path");
  fs::path probe = p;
  while (!fs::exists(probe, ec)) {
    if (!probe.has_parent_path() || probe.parent_path() == probe) break;
    probe = probe.parent_path();
  }
  if (!fs::is_directory(probe, ec)) {
    throw std::runtime_error(dir + ": output folder: '" + probe.string() + "' exists and is not a folder");
  }
  if (access(probe.c_str(), W_OK | X_OK) != 0) {
    throw std::runtime_error(dir + ": output folder: '" + probe.string() + "' is not writable");
  }
}

void clearOwnedOutputs(const std::string& dir) {
  // only the files a run writes; anything else the user keeps there stays
  for (const char* name : {"metrics.json", "timeseries.csv", "timeseries.csv.tmp", "errors.png",
                           "path.png", "video.mp4"}) {
    std::error_code ec;
    fs::remove(fs::path(dir) / name, ec);
    if (ec) throw std::runtime_error(dir + "/" + name + ": cannot remove the old output (" + ec.message() + ")");
  }
}

}  // namespace rcmsim::app
