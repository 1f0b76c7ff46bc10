#include "rcmsim/app/regression_suite.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <thread>

#include "rcmsim/app/scenario_input.hpp"
#include "rcmsim/io/input_file.hpp"
#include "rcmsim/run/atomic_file.hpp"
#include "rcmsim/run/exit_code.hpp"
#include "rcmsim/run/metric_columns.hpp"
#include "rcmsim/run/run_outcome.hpp"
#include "rcmsim/run/json_reader.hpp"
#include "rcmsim/run/model_paths.hpp"
#include "rcmsim/run/runner.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"

namespace fs = std::filesystem;

namespace rcmsim::app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(double x) {
  if (!std::isfinite(x)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

std::vector<double> metricValues(const run::FlatJson& j) {
  std::vector<double> v;
  for (const SuiteMetric& m : suiteMetrics()) v.push_back(j.number(m.key).value_or(kNaN));
  return v;
}

// the baseline's own record of what it was made from (baseline.json)
std::string identityJson(const scenario::Scenario& s, const std::string& file) {
  return "{\n  \"scenario\": \"" + s.name + "\",\n  \"mode\": \"" + scenario::toString(s.mode) +
         "\",\n  \"scenario_file_fnv1a64\": \"" + scenarioFileHash(file) + "\"\n}\n";
}

// a baseline is a contract: made from this scenario, and with every compared metric that the
// run measures; each breach is a failure line, and makes the case bad input (exit 2)
void checkBaseline(SuiteCase& c, const scenario::Scenario& s, const std::string& dir,
                   const run::FlatJson& base) {
  const auto breach = [&](const std::string& why) {
    c.failures.push_back("baseline " + dir + ": " + why);
    c.status = run::toInt(run::ExitCode::kBadInput);
  };
  const std::string id_path = dir + "/baseline.json";
  if (!fs::exists(id_path)) {
    breach("no baseline.json (what it was made from): make it again with rcmsim baseline");
  } else {
    const run::FlatJson id = run::FlatJson::readFile(id_path);
    const std::string name = id.text("scenario").value_or("?");
    const std::string mode = id.text("mode").value_or("?");
    const std::string hash = id.text("scenario_file_fnv1a64").value_or("?");
    if (name != s.name) breach("made from scenario '" + name + "', not '" + s.name + "'");
    if (mode != scenario::toString(s.mode)) {
      breach("made in mode " + mode + ", the scenario is " + scenario::toString(s.mode));
    }
    // another version of the same file is what a regression test is for (a changed gain): it
    // is named, not refused
    if (hash != scenarioFileHash(c.file)) {
      std::fprintf(stderr,
                   "rcmsim: warning: %s: the baseline was made from another version of it (file "
                   "hash %s, now %s)\n",
                   c.file.c_str(), hash.c_str(), scenarioFileHash(c.file).c_str());
    }
  }
  for (std::size_t i = 0; i < suiteMetrics().size(); ++i) {
    const SuiteMetric& m = suiteMetrics()[i];
    if (base.has(m.key) && !base.number(m.key) && !base.isNull(m.key)) {
      breach(std::string(m.key) + " is '" + base.text(m.key).value_or("?") + "', not a number");
    } else if (!std::isfinite(c.baseline[i]) && std::isfinite(c.values[i])) {
      // missing or null where the run measures it: nothing to compare is not a pass
      breach(std::string(m.key) + " is missing or null, but the run measures " + fmt(c.values[i]) +
             " " + m.unit);
    }
  }
}

// compares one case with its baseline; appends the failures
void compare(SuiteCase& c, double tolerance) {
  for (std::size_t i = 0; i < suiteMetrics().size(); ++i) {
    const SuiteMetric& m = suiteMetrics()[i];
    const double base = c.baseline[i], now = c.values[i];
    if (!std::isfinite(base)) continue;  // not measured in the baseline (kinematic: no force)
    char buf[256];
    if (!std::isfinite(now)) {
      std::snprintf(buf, sizeof buf, "%s: baseline %.6g %s, not measured now", m.label, base,
                    m.unit);
      c.failures.emplace_back(buf);
      continue;
    }
    const double limit = base + tolerance * std::abs(base);
    if (now > limit) {
      std::snprintf(
          buf, sizeof buf, "%s: baseline %.6g %s, now %.6g %s (+%.3g %%, tolerance %.3g %%)",
          m.label, base, m.unit, now, m.unit,
          base != 0.0 ? 100.0 * (now - base) / std::abs(base) : INFINITY, 100.0 * tolerance);
      c.failures.emplace_back(buf);
    }
  }
}

SuiteCase runCase(const std::string& file, const SuiteOptions& opt, const std::string& model_dir) {
  SuiteCase c;
  c.file = file;
  c.values.assign(suiteMetrics().size(), kNaN);
  c.baseline.assign(suiteMetrics().size(), kNaN);
  const auto start = std::chrono::steady_clock::now();
  if (opt.stop != nullptr && opt.stop->load() != 0) {
    c.name = fs::path(file).stem().string();
    c.status = run::toInt(run::ExitCode::kAborted);
    c.interrupted = true;
    c.failures.push_back("not run: interrupted by signal " + std::to_string(opt.stop->load()));
    return c;
  }
  std::optional<scenario::Scenario> loaded;
  try {
    const scenario::Scenario s = scenario::loadScenario(file);
    loaded = s;
    c.name = s.name;
    const std::string dir = opt.out_dir + "/" + s.name;
    run::Runner runner(s, model_dir);
    if (opt.timeseries) checkCsvBudget(s, s.duration, runner.robot().arm.dof, opt.max_csv_bytes);
    fs::create_directories(dir);
    clearOwnedOutputs(dir);
    run::RunOptions ro;
    if (opt.timeseries) ro.out_dir = dir;
    ro.stop = opt.stop;
    const run::RunMetrics m = runner.run(ro);
    c.interrupted = !m.completed && m.abort_reason == "interrupted";
    const std::string json = run::metricsToJson(m);
    // an interrupted run is marked as such in its metrics.json, and is never a baseline; nor is
    // one that never reached the insertion (its statistics are all null), unless asked for
    const bool incomplete = opt.baseline && !m.reached_insertion && !opt.allow_incomplete;
    if ((!c.interrupted || opt.keep_interrupted) && !incomplete) {
      run::writeFileAtomically(dir + "/metrics.json", json);
      if (opt.baseline) run::writeFileAtomically(dir + "/baseline.json", identityJson(s, file));
    }
    if (incomplete && !c.interrupted) {
      c.failures.push_back("not stored: the run never reached the insertion, so its statistics "
                           "are null (--allow-incomplete stores it anyway)");
    }
    // the values compared are the ones written (17 digits: the same bits read back)
    c.values = metricValues(run::FlatJson::parse(json, dir + "/metrics.json"));
    const run::RunOutcome o = run::outcomeOf(m);
    c.status = run::toInt(o.code);
    if (o.code == run::ExitCode::kAborted) {
      c.failures.push_back("aborted: " + o.summary());
    } else {
      c.failures.insert(c.failures.end(), o.reasons.begin(), o.reasons.end());
    }
  } catch (const std::exception& e) {
    c.status = run::toInt(run::ExitCode::kBadInput);
    c.failures.emplace_back(e.what());
  }
  if (c.name.empty()) c.name = fs::path(file).stem().string();
  if (!opt.baseline_dir.empty() && c.status != run::toInt(run::ExitCode::kBadInput)) {
    const std::string base = opt.baseline_dir + "/" + c.name + "/metrics.json";
    if (!fs::exists(base)) {
      c.failures.push_back("no baseline: " + base + " does not exist");
    } else {
      try {
        const run::FlatJson j = run::FlatJson::readFile(base);
        c.baseline = metricValues(j);
        if (loaded) checkBaseline(c, *loaded, opt.baseline_dir + "/" + c.name, j);
        compare(c, opt.tolerance);
      } catch (const std::exception& e) {
        c.failures.emplace_back(e.what());
        c.status = run::toInt(run::ExitCode::kBadInput);
      }
    }
  }
  c.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return c;
}

std::string xmlEscape(const std::string& s) {
  std::string r;
  for (char ch : s) {
    switch (ch) {
      case '&':
        r += "&amp;";
        break;
      case '<':
        r += "&lt;";
        break;
      case '>':
        r += "&gt;";
        break;
      case '"':
        r += "&quot;";
        break;
      case '\'':
        r += "&apos;";
        break;
      default:
        // control characters other than tab and newline are not allowed in XML 1.0
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n') {
          r += ' ';
        } else {
          r += ch;
        }
    }
  }
  return r;
}

}  // namespace

std::string scenarioFileHash(const std::string& file) {
  const std::string bytes = io::readInputFile(file);
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char ch : bytes) {
    h ^= ch;
    h *= 0x100000001b3ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

const std::vector<SuiteMetric>& suiteMetrics() {
  // from the shared metric table (run::metricColumns), as in sweep.csv and compare.csv
  static const std::vector<SuiteMetric> m = [] {
    std::vector<SuiteMetric> v;
    for (const char* name : {"rcm_error_max_m", "rcm_error_rms_m", "path_error_rms_m",
                             "rcm_drift_slope_m_per_s", "rcm_drift_end_over_start",
                             "trocar_force_max_n"}) {
      const run::MetricColumn& c = run::metricColumn(name);
      v.push_back({c.json_key, c.label, c.unit});
    }
    return v;
  }();
  return m;
}

std::vector<std::string> collectScenarioFiles(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> here;
      for (const auto& e : fs::directory_iterator(p)) {
        if (e.is_regular_file() && (e.path().extension() == ".yaml" || e.path().extension() == ".yml"))
          here.push_back(e.path().string());
      }
      if (here.empty()) throw std::invalid_argument(p + ": no scenario (*.yaml, *.yml) in this folder");
      std::sort(here.begin(), here.end());
      files.insert(files.end(), here.begin(), here.end());
    } else if (fs::is_regular_file(p, ec)) {
      files.push_back(p);
    } else if (fs::exists(p, ec)) {
      throw std::invalid_argument(p + ": is a device, pipe or socket, not a scenario file or folder");
    } else {
      throw std::invalid_argument(p + ": no such scenario file or folder");
    }
  }
  return files;
}

std::vector<SuiteCase> runSuite(const SuiteOptions& opt) {
  const std::vector<std::string> files = collectScenarioFiles(opt.paths);
  // names must be unique: each case owns out_dir/<name>/
  std::map<std::string, std::string> seen;
  for (const std::string& f : files) {
    std::string name;
    try {
      name = scenario::loadScenario(f).name;
    } catch (const std::exception&) {
      continue;  // reported as a failing case
    }
    const auto [it, fresh] = seen.emplace(name, f);
    if (!fresh) {
      throw std::invalid_argument(f + ": name '" + name + "' is also the name of " + it->second +
                                  " (each scenario of a suite needs its own name)");
    }
  }
  const std::string model_dir = opt.model_dir.empty() ? run::findModelDir() : opt.model_dir;
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs =
      std::max(1, std::min<int>(opt.jobs > 0 ? opt.jobs : hw, static_cast<int>(files.size())));
  std::vector<SuiteCase> cases(files.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&]() {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= files.size()) return;
      cases[i] = runCase(files[i], opt, model_dir);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  return cases;
}

std::string junitReport(const std::vector<SuiteCase>& cases) {
  long long failures = 0, errors = 0;
  double total = 0.0;
  for (const SuiteCase& c : cases) {
    if (c.status == run::toInt(run::ExitCode::kBadInput)) {
      ++errors;
    } else if (!c.passed()) {
      ++failures;
    }
    total += c.time_s;
  }
  char buf[256];
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  std::snprintf(buf, sizeof buf,
                "<testsuites tests=\"%zu\" failures=\"%lld\" errors=\"%lld\" time=\"%.3f\">\n",
                cases.size(), failures, errors, total);
  x += buf;
  std::snprintf(buf, sizeof buf,
                "  <testsuite name=\"rcmsim\" tests=\"%zu\" failures=\"%lld\" errors=\"%lld\" "
                "skipped=\"0\" time=\"%.3f\">\n",
                cases.size(), failures, errors, total);
  x += buf;
  for (const SuiteCase& c : cases) {
    std::snprintf(buf, sizeof buf, "%.3f", c.time_s);
    x += "    <testcase classname=\"rcmsim.scenarios\" name=\"" + xmlEscape(c.name) + "\" file=\"" +
         xmlEscape(c.file) + "\" time=\"" + buf + "\"";
    if (c.passed()) {
      x += "/>\n";
      continue;
    }
    x += ">\n";
    const bool error = c.status == run::toInt(run::ExitCode::kBadInput);
    std::string text;
    for (const auto& f : c.failures) text += f + "\n";
    x += std::string("      <") + (error ? "error" : "failure") + " message=\"" +
         xmlEscape(c.failures.front()) + "\" type=\"" +
         (error           ? "bad_input"
          : c.status == 3 ? "aborted"
                          : "regression") +
         "\">" + xmlEscape(text) + "</" + (error ? "error" : "failure") + ">\n";
    x += "    </testcase>\n";
  }
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}

std::string suiteTable(const std::vector<SuiteCase>& cases, bool with_baseline) {
  std::string t;
  char buf[512];
  std::size_t w = 8;
  for (const SuiteCase& c : cases) w = std::max(w, c.name.size());
  std::snprintf(buf, sizeof buf, "%-*s  %-6s", static_cast<int>(w), "scenario", "status");
  t += buf;
  const int cell = with_baseline ? 23 : 15;  // "value (baseline)" or "value"
  for (const SuiteMetric& m : suiteMetrics()) {
    std::snprintf(buf, sizeof buf, "  %-*s", cell, m.label);
    t += buf;
  }
  t += "\n";
  for (const SuiteCase& c : cases) {
    std::snprintf(buf, sizeof buf, "%-*s  %-6s", static_cast<int>(w), c.name.c_str(),
                  c.passed() ? "pass" : "FAIL");
    t += buf;
    for (std::size_t i = 0; i < suiteMetrics().size(); ++i) {
      std::string text = fmt(c.values[i]);
      if (with_baseline) text += " (" + fmt(c.baseline[i]) + ")";
      std::snprintf(buf, sizeof buf, "  %-*s", cell, text.c_str());
      t += buf;
    }
    t += "\n";
  }
  return t;
}

}  // namespace rcmsim::app
