// `rcmsim test` and `rcmsim baseline`.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "rcmsim/app/arg_parser.hpp"
#include "rcmsim/app/commands.hpp"
#include "rcmsim/app/interrupt.hpp"
#include "rcmsim/app/scenario_input.hpp"
#include "rcmsim/app/regression_suite.hpp"
#include "rcmsim/run/atomic_file.hpp"
#include "rcmsim/run/exit_code.hpp"

namespace fs = std::filesystem;

namespace rcmsim::app {
namespace {

// the exit status of a suite: 0 when every case passed, else the worst failure (2 bad scenario,
// 3 aborted run, 4 an expect threshold or a baseline comparison)
int suiteStatus(const std::vector<SuiteCase>& cases) {
  int worst = 0;
  for (const SuiteCase& c : cases) {
    if (c.passed()) continue;
    const int s = c.status == 0 ? run::toInt(run::ExitCode::kExpectFailed) : c.status;
    if (worst == 0 || s == run::toInt(run::ExitCode::kBadInput) ||
        (s == run::toInt(run::ExitCode::kAborted) &&
         worst != run::toInt(run::ExitCode::kBadInput))) {
      worst = s;
    }
  }
  return worst;
}

void printFailures(const std::vector<SuiteCase>& cases) {
  for (const SuiteCase& c : cases) {
    for (const auto& f : c.failures) std::printf("  %s: %s\n", c.name.c_str(), f.c_str());
  }
}

}  // namespace

int testCommand(const Args& raw) {
  installInterruptHandlers();  // from the first instruction: start-up included
  ParsedArgs a;
  SuiteOptions opt;
  std::string junit;
  try {
    a = parseCommandArgs("test", raw);
    if (a.positional.empty())
      throw UsageError("test needs at least one scenario file or folder (see --help)");
    opt.paths = a.positional;
    opt.out_dir = a.value("--out", "runs/test");
    opt.baseline_dir = a.value("--baseline");
    opt.model_dir = a.value("--model-dir");
    if (!a.value("--jobs").empty())
      opt.jobs = static_cast<int>(parsePositiveInt(a.value("--jobs"), "--jobs"));
    if (!a.value("--tolerance").empty()) {
      opt.tolerance = parseDouble(a.value("--tolerance"), "--tolerance");
      if (!(opt.tolerance >= 0.0))
        throw UsageError("--tolerance " + a.value("--tolerance") + " must be >= 0");
    }
    if (!a.value("--max-csv-bytes").empty()) {
      opt.max_csv_bytes = static_cast<double>(parsePositiveInt(a.value("--max-csv-bytes"), "--max-csv-bytes"));
    }
    junit = a.value("--junit");
    // checked before the suite runs: a missing folder or a device fails now, not at the end
    if (!junit.empty()) junit = checkOutputFile(junit, "--junit");
  } catch (const UsageError& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kUsage);
  } catch (const std::runtime_error& e) {  // the output's folder: bad input
    printError(e.what());
    return run::toInt(run::ExitCode::kBadInput);
  }
  std::vector<SuiteCase> cases;
  try {
    if (!opt.baseline_dir.empty() && !fs::is_directory(opt.baseline_dir)) {
      throw std::invalid_argument("--baseline " + opt.baseline_dir + ": no such folder");
    }
    collectScenarioFiles(opt.paths);  // bad paths fail before anything runs
    fs::create_directories(opt.out_dir);
    opt.stop = interruptFlag();
    cases = runSuite(opt);
  } catch (const std::exception& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kBadInput);
  }
  std::fputs(suiteTable(cases, !opt.baseline_dir.empty()).c_str(), stdout);
  printFailures(cases);
  std::size_t passed = 0;
  for (const SuiteCase& c : cases) passed += c.passed() ? 1 : 0;
  std::printf("rcmsim test: %zu cases, %zu passed, %zu failed (outputs in %s)\n", cases.size(),
              passed, cases.size() - passed, opt.out_dir.c_str());
  if (!junit.empty()) {
    try {
      run::writeFileAtomically(junit, junitReport(cases));
    } catch (const std::exception& e) {
      printError(e.what());
      return run::toInt(run::ExitCode::kBadInput);
    }
  }
  if (interrupted()) {
    printError("test interrupted by signal " + std::to_string(interruptSignal()) +
               ": the cases cut short or not run are marked in the table" +
               (junit.empty() ? std::string() : " and in " + junit));
    return interruptExitCode();
  }
  return suiteStatus(cases);
}

int baselineCommand(const Args& raw) {
  installInterruptHandlers();  // from the first instruction: start-up included
  ParsedArgs a;
  SuiteOptions opt;
  try {
    a = parseCommandArgs("baseline", raw);
    if (a.positional.empty())
      throw UsageError("baseline needs at least one scenario file or folder (see --help)");
    if (a.value("--out").empty()) throw UsageError("baseline needs --out DIR");
    opt.paths = a.positional;
    opt.out_dir = a.value("--out");
    opt.model_dir = a.value("--model-dir");
    opt.timeseries = false;
    if (!a.value("--jobs").empty())
      opt.jobs = static_cast<int>(parsePositiveInt(a.value("--jobs"), "--jobs"));
  } catch (const UsageError& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kUsage);
  }
  std::vector<SuiteCase> cases;
  try {
    collectScenarioFiles(opt.paths);
    fs::create_directories(opt.out_dir);
    opt.stop = interruptFlag();
    opt.keep_interrupted = false;  // an interrupted run is not a baseline
    opt.baseline = true;
    opt.allow_incomplete = a.has("--allow-incomplete");
    cases = runSuite(opt);
  } catch (const std::exception& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kBadInput);
  }
  std::fputs(suiteTable(cases, false).c_str(), stdout);
  printFailures(cases);
  std::printf("rcmsim baseline: %zu scenarios, metrics in %s/<name>/metrics.json\n", cases.size(),
              opt.out_dir.c_str());
  if (interrupted()) {
    printError("baseline interrupted by signal " + std::to_string(interruptSignal()) +
               ": no metrics.json was written for the cases cut short or not run");
    return interruptExitCode();
  }
  return suiteStatus(cases);
}

}  // namespace rcmsim::app
