// `rcmsim test` and `rcmsim baseline`: a folder of scenarios as a regression suite.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "rcmsim/app/scenario_input.hpp"

namespace rcmsim::app {

/// One compared metric of a test case (metrics.json key, unit).
struct SuiteMetric {
  const char* key;    ///< dotted metrics.json key, e.g. "insertion.rcm_error_m.max"
  const char* label;  ///< short name for the table and the failure text
  const char* unit;   ///< unit for the failure text
};

/// The metrics `test --baseline` compares: a case fails when one grows beyond the tolerance.
/// Wall-clock fields are never compared.
const std::vector<SuiteMetric>& suiteMetrics();

/// Settings of one `test` or `baseline` invocation.
struct SuiteOptions {
  std::vector<std::string> paths;  ///< scenario files or folders (every *.yaml and *.yml, not recursive)
  std::string out_dir;             ///< each case writes DIR/<name>/metrics.json (+ timeseries.csv)
  std::string baseline_dir;        ///< test: compare with DIR/<name>/metrics.json (empty: none)
  double tolerance{0.1};           ///< 1: relative growth allowed over the baseline
  int jobs{0};                     ///< worker threads; 0: all cores
  std::string model_dir;           ///< empty: run::findModelDir()
  bool timeseries{true};           ///< also write each case's timeseries.csv
  /// bytes: a case whose timeseries.csv would exceed this is bad input before it runs
  /// (checkCsvBudget, as `run`)
  double max_csv_bytes{kDefaultMaxCsvBytes};
  /// polled before each case and by each run: non-zero stops the suite (the running cases end
  /// "interrupted", the others are not run); not owned, may be null
  const std::atomic<int>* stop{nullptr};
  bool keep_interrupted{true};  ///< write the metrics.json of an interrupted case (not a baseline)
  /// baseline: store only cases that reached the insertion (else the case fails, naming
  /// --allow-incomplete), each with its baseline.json (scenario name, mode, file hash)
  bool baseline{false};
  bool allow_incomplete{false};  ///< baseline --allow-incomplete: store such cases too
};

/// The FNV-1a 64-bit hash of a scenario file's bytes, as 16 hex digits: what baseline.json
/// records and `test --baseline` compares (another version of the file is named in a warning;
/// another scenario name or mode fails the case as bad input).
std::string scenarioFileHash(const std::string& file);

/// The outcome of one scenario.
struct SuiteCase {
  std::string file;                   ///< the scenario file
  std::string name;                   ///< the scenario's `name` (the folder under out_dir)
  int status{0};                      ///< the run's exit status (0, 2, 3 or 4)
  std::vector<std::string> failures;  ///< one line each; empty when the case passed
  std::vector<double> values;         ///< suiteMetrics() of this run (NaN: not measured)
  std::vector<double> baseline;       ///< the same from the baseline (NaN: none)
  double time_s{0.0};                 ///< s, wall-clock time of the case
  bool interrupted{false};            ///< cut short or never run because of SuiteOptions::stop
  bool passed() const { return failures.empty(); }
};

/// Returns the scenario files under `paths` (a file as given; a folder: its *.yaml, sorted);
/// throws std::invalid_argument for a path that does not exist or a folder without scenarios.
std::vector<std::string> collectScenarioFiles(const std::vector<std::string>& paths);

/// Runs every scenario on `jobs` threads, writes each case's metrics.json and timeseries.csv
/// under out_dir/<name>/ and, with a baseline, compares. Cases come back in file order, the same
/// for any jobs. A case passes when its run completes, meets its `expect` and (with a baseline)
/// no compared metric exceeds baseline + tolerance * |baseline|. Throws std::invalid_argument
/// when two scenarios share a name.
std::vector<SuiteCase> runSuite(const SuiteOptions& options);

/// The JUnit XML report of the cases: one testsuite "rcmsim", one testcase per scenario, a
/// <failure> with the failure lines for each failing case.
std::string junitReport(const std::vector<SuiteCase>& cases);

/// The summary table: scenario, status, and each compared metric (with its baseline).
std::string suiteTable(const std::vector<SuiteCase>& cases, bool with_baseline);

}  // namespace rcmsim::app
