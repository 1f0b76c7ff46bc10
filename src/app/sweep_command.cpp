// `rcmsim sweep` and `rcmsim sweep-merge` (parameter grids).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "rcmsim/app/arg_parser.hpp"
#include "rcmsim/app/commands.hpp"
#include "rcmsim/app/html_report.hpp"
#include "rcmsim/app/interrupt.hpp"
#include "rcmsim/app/scenario_input.hpp"
#include "rcmsim/app/sweep_grid.hpp"
#include "rcmsim/scenario/param_override.hpp"
#include "rcmsim/app/sweep_plot.hpp"
#include "rcmsim/scenario/scenario_error.hpp"
#include "rcmsim/app/sweep_runner.hpp"
#include "rcmsim/run/exit_code.hpp"

namespace rcmsim::app {

namespace {

// an axis none of whose values loads on the base scenario (a misspelled key, a value of the
// wrong type throughout) is wrong as a whole: refused before anything runs, with the error of
// its first value (exit 2); an axis with some good values only fails the points of the others
void refuseAxesThatNeverLoad(const SweepGrid& grid, const std::string& scenario_path,
                             const std::vector<std::string>& fixed) {
  for (const SweepAxis& axis : grid.axes()) {
    std::string first_error;
    bool loads = false;
    for (const std::string& value : axis.values) {
      std::vector<std::string> params = fixed;
      params.push_back(axis.key + "=" + value);
      try {
        (void)loadScenarioArgs(scenario_path, params);
        loads = true;
        break;
      } catch (const scenario::ScenarioError& e) {
        if (first_error.empty()) first_error = e.what();
      }
    }
    if (!loads) {
      throw std::invalid_argument("sweep axis " + axis.key + ": no value of it gives a valid " +
                                  "scenario; the first: " + first_error);
    }
  }
}

}  // namespace

int sweepCommand(const Args& raw) {
  installInterruptHandlers();  // from the first instruction: start-up included
  ParsedArgs a;
  SweepOptions opt;
  std::vector<SweepAxis> axes;
  try {
    a = parseCommandArgs("sweep", raw);
    if (a.positional.size() != 1) throw UsageError("sweep needs exactly one SCENARIO file");
    if (a.value("--out").empty() && a.value("--resume").empty()) {
      throw UsageError("sweep needs --out DIR (or --resume DIR)");
    }
    if (!a.value("--out").empty() && !a.value("--resume").empty() && a.value("--out") != a.value("--resume")) {
      throw UsageError("--resume DIR is the folder of the interrupted sweep: give it without another --out");
    }
    opt.scenario_path = a.positional[0];
    opt.resume = !a.value("--resume").empty();
    opt.out_dir = opt.resume ? a.value("--resume") : a.value("--out");
    opt.fixed = a.all("--set");
    opt.model_dir = a.value("--model-dir");
    opt.progress = !a.has("--quiet");
    if (!a.value("--jobs").empty()) opt.jobs = static_cast<int>(parsePositiveInt(a.value("--jobs"), "--jobs"));
    // a malformed SPEC or shard is a bad command line (exit 1), like any other option
    try {
      for (const auto& p : a.all("--param")) axes.push_back(parseSweepAxis(p));
      if (!a.value("--shard").empty()) {
        const auto [i, n] = parseShard(a.value("--shard"));
        opt.shard_index = i;
        opt.shard_count = n;
      }
      (void)SweepGrid(axes);
      // a key is either an axis or fixed, not both
      for (const std::string& f : opt.fixed) {
        std::string key;
        try {
          key = scenario::parseParamOverride(f).key;
        } catch (const std::exception&) {
          continue;  // a malformed --set is reported by the loader below, as for run
        }
        for (const SweepAxis& ax : axes) {
          if (ax.key == key) {
            throw std::invalid_argument("--set " + key + ": the key is also a --param axis; give it one way");
          }
        }
      }
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  } catch (const UsageError& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kUsage);
  }
  try {
    const SweepGrid grid(axes);
    // the base scenario must be valid on its own (a bad grid value only fails its own point)
    (void)loadScenarioArgs(opt.scenario_path, opt.fixed);
    refuseAxesThatNeverLoad(grid, opt.scenario_path, opt.fixed);
    checkOutputFolderUsable(opt.out_dir);
    std::filesystem::create_directories(opt.out_dir);
    opt.stop = interruptFlag();
    const SweepSummary s = runSweep(grid, opt);
    if (s.interrupted) {
      printError("sweep interrupted by signal " + std::to_string(interruptSignal()) + ": " +
                 std::to_string(s.finished) + " of " + std::to_string(s.points) +
                 " points are in " + s.csv_path + "; rerun the same command with --resume " +
                 opt.out_dir + " to run the others");
      return interruptExitCode();
    }
    if (s.resumed > 0 && opt.progress) {
      std::printf("sweep: %lld points taken from the interrupted sweep\n", s.resumed);
    }
    std::printf("sweep: %lld points (%lld failed) in %.2f s -> %s\n", s.points, s.failed,
                s.wall_time_s, s.csv_path.c_str());
    // a whole (unsharded) 2-axis sweep gets its heatmaps; a failed picture leaves the CSV valid
    if (axes.size() == 2 && opt.shard_count == 1 && !a.has("--no-plots")) {
      for (const auto& metric : defaultSweepHeatmapMetrics()) {
        const std::string png = opt.out_dir + "/heatmap_" + metric + ".png";
        try {
          writeSweepHeatmap(s.csv_path, metric, png);
          if (opt.progress) std::printf("sweep: heatmap -> %s\n", png.c_str());
        } catch (const std::exception& e) {
          std::fprintf(stderr, "rcmsim: warning: %s not written: %s\n", png.c_str(), e.what());
        }
      }
    }
    // the folder's page: the grid with its statuses and the heatmaps (a shard's CSV is partial)
    if (opt.shard_count == 1) {
      try {
        writeSweepReport(opt.out_dir, std::filesystem::path(s.csv_path).filename().string());
      } catch (const std::exception& e) {
        std::fprintf(stderr, "rcmsim: warning: %s/report.html not written: %s\n", opt.out_dir.c_str(), e.what());
      }
    }
    // every point must pass: a sweep with a failed point exits 4 and names the first
    if (s.failed > 0) {
      printError(std::to_string(s.failed) + " of " + std::to_string(s.points) +
                 " points failed (their rows say why); the first: " + s.first_failure);
      return run::toInt(run::ExitCode::kExpectFailed);
    }
    return 0;
  } catch (const std::exception& e) {
    return failBeforeRun(e);
  }
}

int sweepMergeCommand(const Args& raw) {
  ParsedArgs a;
  try {
    a = parseCommandArgs("sweep-merge", raw);
    if (a.value("--out").empty()) throw UsageError("sweep-merge needs --out FILE.csv");
    (void)checkOutputFile(a.value("--out"), "--out");
    if (a.positional.empty()) throw UsageError("sweep-merge needs at least one SHARD.csv");
  } catch (const UsageError& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kUsage);
  } catch (const std::runtime_error& e) {  // the output's folder: bad input
    printError(e.what());
    return run::toInt(run::ExitCode::kBadInput);
  }
  try {
    mergeSweepCsvs(a.positional, a.value("--out"));
    std::printf("sweep-merge: %zu files -> %s\n", a.positional.size(), a.value("--out").c_str());
    return 0;
  } catch (const std::exception& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kBadInput);
  }
}

}  // namespace rcmsim::app
