#include "rcmsim/app/scenario_input.hpp"

#include "rcmsim/run/timeseries_writer.hpp"
#include "rcmsim/scenario/scenario_error.hpp"
#include <cstdio>
#include <cmath>

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "rcmsim/app/arg_parser.hpp"
#include "rcmsim/run/atomic_file.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"

namespace fs = std::filesystem;

namespace rcmsim::app {

scenario::Scenario loadScenarioArgs(const std::string& path, const std::vector<std::string>& params) {
  std::vector<scenario::ParamOverride> overrides;
  overrides.reserve(params.size());
  for (const auto& p : params) {
    overrides.push_back(scenario::parseParamOverride(p));
    // the same key twice is a typo or a script bug: the last one would win without a word
    for (std::size_t i = 0; i + 1 < overrides.size(); ++i) {
      if (overrides[i].key == overrides.back().key) {
        throw UsageError("--param " + overrides.back().key + " given twice ('" + overrides[i].value +
                         "' and '" + overrides.back().value + "')");
      }
    }
  }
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

std::string checkOutputFile(const std::string& path, const std::string& option) {
  std::string target;
  try {
    target = run::resolveOutputFile(path);
  } catch (const run::OutputPathError& e) {
    throw UsageError(option + ": " + e.what());
  }
  std::error_code ec;
  fs::path folder = fs::path(target).parent_path();
  if (folder.empty()) folder = ".";
  // a folder that is missing or not writable is bad input (exit 2), as for a run's --out DIR
  if (!fs::is_directory(folder, ec)) {
    throw std::runtime_error(option + ": " + path + ": the folder " + folder.string() +
                             " does not exist");
  }
  if (access(folder.c_str(), W_OK | X_OK) != 0) {
    throw std::runtime_error(option + ": " + path + ": the folder " + folder.string() +
                             " is not writable");
  }
  return target;
}

void checkCsvBudget(const scenario::Scenario& s, double t_end, int dof, double max_bytes) {
  const double steps = std::floor(t_end / s.control.period + 1e-9) + 1.0;
  const double rows = std::ceil(steps / s.output.log_every);
  const double columns = run::TimeseriesWriter::columnCount(dof);
  // bytes a field: the shipped runs write 12.9 to 15.6 (a shortest round-trip double and its
  // comma); 17 keeps the estimate above them
  const double bytes = rows * columns * kCsvBytesPerField;
  if (bytes > max_bytes) {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "a timeseries.csv of about %.3g GB (%.4g rows of %.0f columns, %.3g s at one "
                  "row per %d control steps of %g s) is over the budget of %.3g GB: raise "
                  "output.log_every, shorten the run, or allow it with --max-csv-bytes",
                  bytes / 1e9, rows, columns, t_end, s.output.log_every, s.control.period,
                  max_bytes / 1e9);
    throw scenario::ScenarioError(s.source, "output.log_every", buf);
  }
}

void checkVideoBudget(const scenario::Scenario& s, double t_end) {
  const double frames = std::floor(t_end * s.output.fps) + 1.0;
  const double pixels = frames * s.output.width * s.output.height * (s.output.side_by_side ? 2.0 : 1.0);
  if (pixels > kMaxVideoPixels) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "a video of %.4g frames of %dx%d%s (%.3g s at %d fps) is %.3g pixels, over the "
                  "budget of %.3g: lower output.fps, output.width/height, or the duration",
                  frames, s.output.width, s.output.height, s.output.side_by_side ? " x 2" : "", t_end,
                  s.output.fps, pixels, kMaxVideoPixels);
    throw scenario::ScenarioError(s.source, "output.fps", buf);
  }
}

void clearOwnedOutputs(const std::string& dir) {
  // only the files a run writes; anything else the user keeps there stays
  for (const char* name : {"metrics.json", "timeseries.csv", "timeseries.csv.tmp", "video.mp4",
                           "errors.png", "errors.svg", "errors.gp", "path.png", "path.svg",
                           "path.gp", "force.png", "force.svg", "force.gp", "report.html",
                           "scenario.yaml"}) {
    std::error_code ec;
    fs::remove(fs::path(dir) / name, ec);
    if (ec) throw std::runtime_error(dir + "/" + name + ": cannot remove the old output (" + ec.message() + ")");
  }
}

}  // namespace rcmsim::app
