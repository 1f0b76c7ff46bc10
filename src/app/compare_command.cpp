// `rcmsim compare`: one scenario under several controller methods, run side by side.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "rcmsim/app/arg_parser.hpp"
#include "rcmsim/app/commands.hpp"
#include "rcmsim/app/csv_record.hpp"
#include "rcmsim/app/html_report.hpp"
#include "rcmsim/app/interrupt.hpp"
#include "rcmsim/scenario/scenario_yaml.hpp"
#include "rcmsim/app/plot_collector.hpp"
#include "rcmsim/app/scenario_input.hpp"
#include "rcmsim/app/sweep_grid.hpp"
#include "rcmsim/plot/run_figures.hpp"
#include "rcmsim/run/atomic_file.hpp"
#include "rcmsim/app/run_folder.hpp"
#include "rcmsim/scenario/enum_names.hpp"
#include "rcmsim/run/exit_code.hpp"
#include "rcmsim/run/metric_columns.hpp"
#include "rcmsim/run/run_outcome.hpp"
#include "rcmsim/run/runner.hpp"
#include "rcmsim/scenario/path_points.hpp"

namespace fs = std::filesystem;

namespace rcmsim::app {
namespace {

// control.method's names, from the one table (scenario/enum_names.hpp)
const std::vector<std::string>& knownMethods() {
  static const std::vector<std::string> m = [] {
    std::vector<std::string> v;
    for (const auto& c : scenario::enumChoices<scenario::ControlMethodKind>()) v.push_back(c.first);
    return v;
  }();
  return m;
}

std::vector<std::string> parseMethods(const std::string& list) {
  std::vector<std::string> out;
  // "a,", ",a" and "a,,b" name an empty method: a typo, not a shorter list
  if (list.empty() || list.front() == ',' || list.back() == ',' ||
      list.find(",,") != std::string::npos) {
    throw UsageError("--methods: '" + list + "' has an empty name (expected NAME[,NAME...] of " +
                     scenario::enumNameList<scenario::ControlMethodKind>() + ")");
  }
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto& known = knownMethods();
    if (std::find(known.begin(), known.end(), item) == known.end()) {
      throw UsageError("--methods: unknown method '" + item + "' (expected " +
                       scenario::enumNameList<scenario::ControlMethodKind>() + ")");
    }
    if (std::find(out.begin(), out.end(), item) != out.end()) {
      throw UsageError("--methods: '" + item + "' is listed twice");
    }
    out.push_back(item);
  }
  if (out.empty()) throw UsageError("--methods: no method given");
  return out;
}

// one method's run
struct MethodRun {
  std::string method;
  std::unique_ptr<run::Runner> runner;
  std::unique_ptr<PlotCollector> plots;
  run::RunMetrics metrics;
  bool ran{false};
  int status{0};
  std::string reason;
};

std::string num(double x) { return std::isfinite(x) ? formatDouble(x) : std::string(); }

const char* kCompareColumns =
    "method,status,reason,completed,end_reason,sim_time_s,approach_duration_s,"
    "insertion_duration_s,path_progress,rcm_error_max_m,rcm_error_rms_m,path_error_rms_m,"
    "path_error_max_m,trocar_force_max_n,admissible,max_velocity_ratio,max_acceleration_ratio,"
    "max_jerk_ratio,limited_steps,controller_us_per_step,realtime_factor";

// the metrics of a row as text, blank where never measured (the same values as metrics.json)
std::vector<std::string> rowFields(const MethodRun& r) {
  const run::RunMetrics& m = r.metrics;
  std::vector<std::string> f = {r.method, std::to_string(r.status), r.reason};
  if (!r.ran) {
    f.resize(21);
    return f;
  }
  const bool ins = m.reached_insertion;
  f.push_back(m.completed ? "true" : "false");
  f.push_back(m.end_reason);
  f.push_back(num(m.sim_time_s));
  f.push_back(ins ? num(m.approach_duration_s) : "");
  f.push_back(ins ? num(m.insertion_duration_s) : "");
  f.push_back(num(m.path_progress));
  for (const char* c : {"rcm_error_max_m", "rcm_error_rms_m", "path_error_rms_m", "path_error_max_m",
                        "trocar_force_max_n"}) {
    f.push_back(num(run::metricColumn(c).value(m)));
  }
  f.push_back(m.admissible() ? "true" : "false");
  f.push_back(num(m.max_velocity_ratio));
  f.push_back(num(m.max_acceleration_ratio));
  f.push_back(num(m.max_jerk_ratio));
  f.push_back(std::to_string(m.limited_steps));
  f.push_back(m.control_steps > 0 ? num(1e6 * m.controller_wall_time_s / m.control_steps) : "");
  f.push_back(num(m.realtimeFactor()));
  return f;
}

std::string compareCsv(const std::vector<MethodRun>& runs) {
  std::string out = std::string(kCompareColumns) + "\n";
  for (const auto& r : runs) {
    const std::vector<std::string> f = rowFields(r);
    for (std::size_t i = 0; i < f.size(); ++i) out += (i ? "," : "") + csvField(f[i]);
    out += "\n";
  }
  return out;
}

std::string cell(const std::string& s, const char* fallback = "-") {
  if (s.empty()) return fallback;
  std::string r;
  for (char c : s) r += (c == '|') ? '/' : c;
  return r;
}

std::string sig3(double x, double scale) {
  if (!std::isfinite(x)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x * scale);
  return buf;
}

std::string compareMarkdown(const std::string& scenario_path, const std::vector<MethodRun>& runs) {
  std::ostringstream os;
  os << "# rcmsim compare: " << scenario_path << "\n\n"
     << "Errors over the insertion phase; `-`: never measured (the run did not reach the "
        "insertion, or has no trocar). Wall-clock figures vary between runs; every other "
        "figure is deterministic.\n\n"
     << "| method | status | RCM max [um] | RCM RMS [um] | path RMS [um] | path max [um] | "
        "force max [N] | insertion [s] | progress | admissible | net steps | controller "
        "[us/step] |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& r : runs) {
    const run::RunMetrics& m = r.metrics;
    const bool ins = r.ran && m.reached_insertion;
    const double nan = std::nan("");
    os << "| " << r.method << " | " << r.status << (r.reason.empty() ? "" : " (" + cell(r.reason) + ")")
       << " | " << sig3(ins ? m.rcm_error_m.max() : nan, 1e6) << " | "
       << sig3(ins ? m.rcm_error_m.rms() : nan, 1e6) << " | "
       << sig3(ins ? m.path_error_m.rms() : nan, 1e6) << " | "
       << sig3(ins ? m.path_error_m.max() : nan, 1e6) << " | "
       << sig3(ins && m.has_trocar ? m.trocar_force_n.max() : nan, 1.0) << " | "
       << sig3(ins ? m.insertion_duration_s : nan, 1.0) << " | "
       << sig3(r.ran ? m.path_progress : nan, 1.0) << " | "
       << (r.ran ? (m.admissible() ? "yes" : "no") : "-") << " | "
       << (r.ran ? std::to_string(m.limited_steps) : "-") << " | "
       << sig3(r.ran && m.control_steps > 0 ? m.controller_wall_time_s / m.control_steps : nan, 1e6)
       << " |\n";
  }
  return os.str();
}

void statusOf(MethodRun& r) {
  const run::RunOutcome o = run::outcomeOf(r.metrics);
  r.status = run::toInt(o.code);
  r.reason = o.summary();
}

}  // namespace

int compareCommand(const Args& raw) {
  installInterruptHandlers();  // from the first instruction: start-up included
  ParsedArgs a;
  std::vector<std::string> methods;
  int jobs = 0;
  std::optional<double> max_time;
  double max_csv_bytes = kDefaultMaxCsvBytes;
  try {
    a = parseCommandArgs("compare", raw);
    if (a.positional.size() != 1) throw UsageError("compare needs exactly one SCENARIO file (see --help)");
    if (a.value("--out").empty()) throw UsageError("compare needs --out DIR");
    methods = parseMethods(a.value("--methods", scenario::enumNameList<scenario::ControlMethodKind>(",")));
    if (!a.value("--jobs").empty()) jobs = static_cast<int>(parsePositiveInt(a.value("--jobs"), "--jobs"));
    if (!a.value("--max-time").empty()) {
      max_time = parseDouble(a.value("--max-time"), "--max-time");
      if (!(*max_time > 0.0)) throw UsageError("--max-time " + a.value("--max-time") + " must be > 0 s");
    }
    if (!a.value("--max-csv-bytes").empty()) {
      max_csv_bytes = static_cast<double>(parsePositiveInt(a.value("--max-csv-bytes"), "--max-csv-bytes"));
    }
    for (const auto& p : a.all("--param")) {
      if (scenario::parseParamOverride(p).key == "control.method") {
        throw UsageError("--param control.method: compare sets the method itself; use --methods");
      }
    }
  } catch (const std::exception& e) {
    return failBeforeRun(e);
  }
  const std::string scenario_path = a.positional[0];
  const std::string out_dir = a.value("--out");

  // every method's scenario, runner and checks before anything is written
  std::vector<MethodRun> runs(methods.size());
  try {
    checkOutputFolderUsable(out_dir);
    sim::MjModelShared world;
    for (std::size_t i = 0; i < methods.size(); ++i) {
      std::vector<std::string> params = a.all("--param");
      params.push_back("control.method=" + methods[i]);
      scenario::Scenario s = loadScenarioArgs(scenario_path, params);
      if (a.has("--no-expect")) s.expect = scenario::ExpectConfig{};
      run::checkStepBudget(s, max_time, run::kDefaultMaxControlSteps);
      runs[i].method = methods[i];
      // the methods share one world: only the controller differs
      runs[i].runner = std::make_unique<run::Runner>(s, a.value("--model-dir"), world);
      checkCsvBudget(s, max_time ? std::min(*max_time, s.duration) : s.duration,
                     runs[i].runner->robot().arm.dof, max_csv_bytes);
      if (!world && s.mode == scenario::Mode::kDynamic) world = runs[i].runner->worldModel();
    }
  } catch (const std::exception& e) {
    return failBeforeRun(e);
  }
  const scenario::Scenario& s0 = runs[0].runner->scenario();
  const bool plots = s0.output.plots && !a.has("--no-plots");
  try {
    if (plots) plot::findGnuplot();
  } catch (const std::exception& e) {
    return failBeforeRun(e);
  }
  try {
    try {
      fs::create_directories(out_dir);
      for (const char* name : {"compare.csv", "compare.md", "compare_errors.png",
                               "compare_errors.svg", "compare_errors.gp"}) {
        fs::remove(fs::path(out_dir) / name);
      }
    } catch (const std::exception& e) {
      throw std::runtime_error(out_dir + ": cannot prepare the output folder (" + e.what() + ")");
    }
    for (const auto& r : runs) RunFolder((fs::path(out_dir) / r.method).string()).prepare();
    // an earlier comparison's folders of the methods not run now would read as this one's:
    // their rcmsim files are removed (the folder too, once empty; a user's file stays)
    for (const std::string& m : knownMethods()) {
      if (std::find(methods.begin(), methods.end(), m) != methods.end()) continue;
      const fs::path old = fs::path(out_dir) / m;
      if (!fs::is_directory(old)) continue;
      clearOwnedOutputs(old.string());
      std::error_code ec;
      if (fs::is_empty(old, ec)) fs::remove(old, ec);
    }
  } catch (const std::exception& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kBadInput);
  }

  // the runs, on worker threads; each writes its own folder
  const double t_end = max_time ? std::min(*max_time, s0.duration) : s0.duration;
  const long long expected_steps = static_cast<long long>(t_end / s0.control.period) + 1;
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int workers = std::min<int>(jobs > 0 ? jobs : hw, static_cast<int>(runs.size()));
  std::atomic<std::size_t> next{0};
  std::mutex print_mutex;
  const bool quiet = a.has("--quiet");
  auto work = [&]() {
    for (std::size_t i = next++; i < runs.size(); i = next++) {
      MethodRun& r = runs[i];
      if (plots) r.plots = std::make_unique<PlotCollector>(expected_steps);
      run::RunOptions opt;
      opt.out_dir = (fs::path(out_dir) / r.method).string();
      opt.max_sim_time = max_time;
      opt.observer = r.plots.get();
      opt.stop = interruptFlag();
      try {
        r.metrics = r.runner->run(opt);
        r.ran = true;
        statusOf(r);
      } catch (const std::exception& e) {
        r.status = run::toInt(run::ExitCode::kAborted);
        r.reason = std::string("run failed: ") + e.what();
      }
      if (!quiet) {
        std::lock_guard<std::mutex> lock(print_mutex);
        std::fprintf(stderr, "rcmsim compare: %s done (status %d)\n", r.method.c_str(), r.status);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) pool.emplace_back(work);
  for (auto& t : pool) t.join();

  // each method's metrics and plots, then the side-by-side files
  try {
    std::vector<std::pair<std::string, const plot::RunSeries*>> series;
    for (const auto& r : runs) {
      const RunFolder folder((fs::path(out_dir) / r.method).string());
      if (r.plots && folder.writeFigures(*r.plots, r.runner->scenario())) {
        series.emplace_back(r.method, &r.plots->series);
      }
      folder.writeResults(r.runner->scenario(), r.ran ? &r.metrics : nullptr);
    }
    run::writeFileAtomically(out_dir + "/compare.csv", compareCsv(runs));
    run::writeFileAtomically(out_dir + "/compare.md", compareMarkdown(scenario_path, runs));
    if (!series.empty()) plot::writeCompareFigure(out_dir, series);
  } catch (const std::exception& e) {
    printError(std::string("compare failed: ") + e.what());
    return run::toInt(run::ExitCode::kAborted);
  }

  std::fputs(compareMarkdown(scenario_path, runs).c_str(), stdout);
  std::printf("\noutputs: %s/ (compare.csv, compare.md%s, <method>/)\n", out_dir.c_str(),
              plots ? ", compare_errors.png" : "");
  if (interruptSignal() != 0) {
    printError("compare interrupted by signal " + std::to_string(interruptSignal()));
    return interruptExitCode();
  }
  std::size_t failed = 0;
  const MethodRun* first = nullptr;
  for (const auto& r : runs) {
    if (r.status != 0) {
      ++failed;
      if (!first) first = &r;
    }
  }
  if (failed > 0) {
    printError(std::to_string(failed) + " of " + std::to_string(runs.size()) +
               " methods failed; first: " + first->method + " (status " +
               std::to_string(first->status) + "): " + first->reason);
    return run::toInt(run::ExitCode::kExpectFailed);
  }
  return 0;
}

}  // namespace rcmsim::app
