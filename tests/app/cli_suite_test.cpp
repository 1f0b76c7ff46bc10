// `rcmsim test` and `rcmsim baseline` through the command line, and the drift expect keys.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "cli_test_util.hpp"

namespace rcmsim::testing {
namespace {

const std::string kScenarios = RCMSIM_SCENARIO_DIR "/";

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

int countOf(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

// a short kinematic suite (fast): the paper's replication and a copy with a worse gain
std::string copyScenario(const ScratchDir& tmp, const std::string& folder,
                         const std::string& extra) {
  std::filesystem::create_directories(tmp / folder);
  std::string text = readFile(kScenarios + "paper_replication.yaml");
  // the csv path is relative to the scenario's folder: point it back at the shipped one
  const std::string key = "file: paper_replication_path.csv";
  const auto at = text.find(key);
  if (at != std::string::npos)
    text.replace(at, key.size(), "file: " + kScenarios + "paper_replication_path.csv");
  text += extra;
  writeText(tmp / (folder + "/paper_replication.yaml"), text);
  return tmp / folder;
}

TEST(CliSuite, BaselineThenTestPassesAtZeroToleranceAndWritesJUnit) {
  ScratchDir tmp("suite_pass");
  const std::string suite = copyScenario(tmp, "suite", "");
  const CommandResult b = rcmsim("baseline '" + suite + "' --out '" + (tmp / "base") + "'", tmp);
  ASSERT_EQ(b.status, 0) << b.out << b.err;
  ASSERT_TRUE(std::filesystem::exists(tmp / "base/paper_replication/metrics.json"));
  EXPECT_FALSE(std::filesystem::exists(tmp / "base/paper_replication/timeseries.csv"));
  // the same binary and scenario: every compared metric is bit-identical, so tolerance 0 passes
  const CommandResult t =
      rcmsim("test '" + suite + "' --baseline '" + (tmp / "base") + "' --tolerance 0 --junit '" +
                 (tmp / "r.xml") + "' --out '" + (tmp / "out") + "'",
             tmp);
  ASSERT_EQ(t.status, 0) << t.out << t.err;
  EXPECT_NE(t.out.find("1 cases, 1 passed, 0 failed"), std::string::npos) << t.out;
  const std::string x = readFile(tmp / "r.xml");
  EXPECT_EQ(x.rfind("<?xml version=\"1.0\"", 0), 0u);
  EXPECT_NE(x.find("<testsuite name=\"rcmsim\" tests=\"1\" failures=\"0\" errors=\"0\""),
            std::string::npos)
      << x;
  EXPECT_EQ(countOf(x, "<testcase "), 1);
  EXPECT_EQ(countOf(x, "<failure"), 0);
  EXPECT_EQ(countOf(x, "</testsuite>"), 1);
  EXPECT_TRUE(std::filesystem::exists(tmp / "out/paper_replication/timeseries.csv"));
}

TEST(CliSuite, AWorseGainFailsTheCaseNamingTheMetric) {
  ScratchDir tmp("suite_fail");
  const std::string good = copyScenario(tmp, "good", "");
  ASSERT_EQ(rcmsim("baseline '" + good + "' --out '" + (tmp / "base") + "'", tmp).status, 0);
  // the same scenario with a slower alignment: a larger RCM error, same name
  std::string text = readFile(good + "/paper_replication.yaml");
  const auto at = text.find("lambda: 10");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 10, "lambda: 2");
  std::filesystem::create_directories(tmp / "worse");
  writeText(tmp / "worse/paper_replication.yaml", text);
  const CommandResult t =
      rcmsim("test '" + (tmp / "worse") + "' --baseline '" + (tmp / "base") + "' --junit '" +
                 (tmp / "r.xml") + "' --out '" + (tmp / "out") + "'",
             tmp);
  EXPECT_EQ(t.status, 4) << t.out << t.err;
  EXPECT_NE(t.out.find("FAIL"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("rcm_max: baseline"), std::string::npos) << t.out;
  const std::string x = readFile(tmp / "r.xml");
  EXPECT_NE(x.find("failures=\"1\""), std::string::npos) << x;
  EXPECT_EQ(countOf(x, "<failure "), 1);
  EXPECT_NE(x.find("rcm_max: baseline"), std::string::npos) << x;
}

// the number at a dotted key path of metrics.json text ("insertion.rcm_error_m.max"): where it
// starts and how long it is (found key by key, each after the one before)
std::pair<std::size_t, std::size_t> jsonNumberAt(const std::string& json, const std::string& path) {
  std::size_t at = 0;
  for (std::size_t a = 0, b; a <= path.size(); a = b + 1) {
    b = path.find('.', a);
    if (b == std::string::npos) b = path.size();
    at = json.find("\"" + path.substr(a, b - a) + "\":", at);
    if (at == std::string::npos) return {std::string::npos, 0};
    at = json.find(':', at) + 1;
  }
  while (json[at] == ' ') ++at;
  const std::size_t end = json.find_first_of(",}\n", at);
  return {at, end - at};
}

// the limit is baseline + tolerance * |baseline| for every compared metric, a negative baseline
// included: a run above its baseline passes within the tolerance and fails beyond it, naming
// the metric (a suite that ignored its tolerance, or scaled a negative baseline by 1 + T,
// fails here)
TEST(CliSuite, EveryComparedMetricPassesWithinTheToleranceAndFailsBeyondIt) {
  ScratchDir tmp("suite_tolerance");
  const std::string suite = copyScenario(tmp, "suite", "");
  ASSERT_EQ(rcmsim("baseline '" + suite + "' --out '" + (tmp / "base") + "'", tmp).status, 0);
  const std::string metrics = tmp / "base/paper_replication/metrics.json";
  const std::string original = readFile(metrics);
  struct Case {
    std::string path, label;
    double scale;             // the baseline is set to scale * (the value measured now)
    double pass_t, fail_t;    // tolerances that pass and fail
  };
  // 1/1.05 of the value: +5 % now; a negative baseline of -1/3 of it: limit (T - 1)/3 of it
  const std::vector<Case> cases = {
      {"insertion.rcm_error_m.max", "rcm_max", 1 / 1.05, 0.1, 0.02},
      {"insertion.rcm_error_m.rms", "rcm_rms", 1 / 1.05, 0.1, 0.02},
      {"insertion.path_error_m.rms", "path_rms", 1 / 1.05, 0.1, 0.02},
      {"insertion.rcm_drift.slope_m_per_s", "rcm_drift_slope", 1 / 1.05, 0.1, 0.02},
      {"insertion.rcm_drift.end_over_start", "rcm_drift_ratio", 1 / 1.05, 0.1, 0.02},
      {"insertion.rcm_drift.slope_m_per_s", "rcm_drift_slope", -1.0 / 3.0, 4.5, 3.5},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.path + " x " + std::to_string(c.scale));
    const auto [at, len] = jsonNumberAt(original, c.path);
    ASSERT_NE(at, std::string::npos);
    const double now = std::stod(original.substr(at, len));
    ASSERT_GT(now, 0.0);  // the cases above assume a positive value now
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", c.scale * now);
    std::string edited = original;
    edited.replace(at, len, buf);
    writeText(metrics, edited);
    const auto test = [&](double t) {
      return rcmsim("test '" + suite + "' --baseline '" + (tmp / "base") + "' --tolerance " + std::to_string(t) +
                        " --out '" + (tmp / "out") + "'",
                    tmp);
    };
    const CommandResult pass = test(c.pass_t);
    EXPECT_EQ(pass.status, 0) << pass.out << pass.err;
    const CommandResult fail = test(c.fail_t);
    EXPECT_EQ(fail.status, 4) << fail.out << fail.err;
    EXPECT_NE(fail.out.find(c.label + ": baseline"), std::string::npos) << fail.out;
    // docs/regression-tests.md's form: "rcm_max: baseline 7.8e-07 m, now 8.2e-07 m (+5 %, tolerance 2 %)"
    if (c.scale > 0.0) {
      EXPECT_TRUE(std::regex_search(fail.out, std::regex(c.label + ": baseline [0-9.e+-]+ [^,]*, now [0-9.e+-]+ [^(]*\\(\\+5 %, tolerance 2 %\\)")))
          << fail.out;
    }
  }
  writeText(metrics, original);
}

// the sixth compared metric, the trocar force max, exists in dynamic runs only
TEST(CliSuite, TheTrocarForceOfADynamicRunIsComparedToo) {
  ScratchDir tmp("suite_force");
  std::filesystem::create_directories(tmp / "suite");
  writeText(tmp / "suite/default.yaml", readFile(kScenarios + "default.yaml"));
  ASSERT_EQ(rcmsim("baseline '" + (tmp / "suite") + "' --out '" + (tmp / "base") + "'", tmp).status, 0);
  const std::string metrics = tmp / "base/default/metrics.json";
  std::string json = readFile(metrics);
  const auto [at, len] = jsonNumberAt(json, "insertion.trocar_force_n.max");
  ASSERT_NE(at, std::string::npos);
  const double now = std::stod(json.substr(at, len));
  ASSERT_GT(now, 0.0);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", now / 1.05);
  json.replace(at, len, buf);
  writeText(metrics, json);
  const auto test = [&](const char* t) {
    return rcmsim("test '" + (tmp / "suite") + "' --baseline '" + (tmp / "base") + "' --tolerance " + t + " --out '" +
                      (tmp / "out") + "'",
                  tmp);
  };
  EXPECT_EQ(test("0.1").status, 0);
  const CommandResult fail = test("0.02");
  EXPECT_EQ(fail.status, 4) << fail.out;
  EXPECT_NE(fail.out.find("force_max: baseline"), std::string::npos) << fail.out;
}

// the suite's exit is the worst of its cases, bad input (2) over an aborted run (3) over a
// missed expectation (4), whatever order the files come in (docs/regression-tests.md)
TEST(CliSuite, TheExitIsBadInputOverAbortOverAMissedExpectInAnyOrder) {
  ScratchDir tmp("suite_precedence");
  std::string text = readFile(copyScenario(tmp, "src", "") + "/paper_replication.yaml");
  const auto named = [&](const std::string& name) {
    std::string t = text;
    t.replace(t.find("name: paper_replication"), 23, "name: " + name);
    return t;
  };
  // the abort is the watchdog on a tiny RCM limit; the miss, an RCM max no run reaches
  std::string abort = named("abort");
  ASSERT_EQ(abort.find("\nwatchdog:"), std::string::npos);
  abort += "watchdog:\n  rcm_error_limit: 1e-12\n";
  std::string miss = named("miss");
  const std::string shipped_max = "  rcm_error_max: 1.0e-6 ";
  ASSERT_NE(miss.find(shipped_max), std::string::npos);
  miss.replace(miss.find(shipped_max), shipped_max.size(), "  rcm_error_max: 1e-12 ");
  const std::string bad = "name: bad\nnot_a_key: 1\n";
  const auto suite = [&](const std::string& folder, const std::vector<std::pair<std::string, std::string>>& files) {
    std::filesystem::create_directories(tmp / folder);
    for (const auto& [file, body] : files) writeText(tmp / (folder + "/" + file), body);
    return rcmsim("test '" + (tmp / folder) + "' --out '" + (tmp / (folder + "_out")) + "'", tmp);
  };
  const CommandResult all = suite("all", {{"a_miss.yaml", miss}, {"b_abort.yaml", abort}, {"c_bad.yaml", bad}});
  EXPECT_EQ(all.status, 2) << all.out << all.err;
  const CommandResult two = suite("two", {{"a_miss.yaml", miss}, {"b_abort.yaml", abort}});
  EXPECT_EQ(two.status, 3) << two.out << two.err;
  const CommandResult reversed = suite("reversed", {{"a_abort.yaml", abort}, {"b_miss.yaml", miss}});
  EXPECT_EQ(reversed.status, 3) << reversed.out << reversed.err;
  const CommandResult one = suite("one", {{"a_miss.yaml", miss}});
  EXPECT_EQ(one.status, 4) << one.out << one.err;
  const CommandResult first_bad = suite("first_bad", {{"a_bad.yaml", bad}, {"b_miss.yaml", miss}});
  EXPECT_EQ(first_bad.status, 2) << first_bad.out << first_bad.err;
}

// docs/regression-tests.md: a baseline folder that does not exist and two scenarios of one
// name are bad input before anything runs; another version of the scenario file is compared,
// with a warning naming it; a name that differs is bad input
TEST(CliSuite, MissingBaselinesDuplicateNamesAndOtherVersionsAreNamed) {
  ScratchDir tmp("suite_names");
  const std::string suite = copyScenario(tmp, "suite", "");
  const CommandResult nobase = rcmsim("test '" + suite + "' --baseline '" + (tmp / "nowhere") + "' --out '" +
                                          (tmp / "o1") + "'", tmp);
  EXPECT_EQ(nobase.status, 2) << nobase.err;
  EXPECT_NE(nobase.err.find("nowhere: no such folder"), std::string::npos) << nobase.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "o1/paper_replication"));
  // the same name twice
  std::filesystem::create_directories(tmp / "twice");
  const std::string text = readFile(suite + "/paper_replication.yaml");
  writeText(tmp / "twice/a.yaml", text);
  writeText(tmp / "twice/b.yaml", text);
  const CommandResult twice = rcmsim("test '" + (tmp / "twice") + "' --out '" + (tmp / "o2") + "'", tmp);
  EXPECT_EQ(twice.status, 2) << twice.err;
  EXPECT_NE(twice.err.find("each scenario of a suite needs its own name"), std::string::npos) << twice.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "o2/paper_replication"));
  // another version of the file: a warning with both hashes, and the comparison as usual
  ASSERT_EQ(rcmsim("baseline '" + suite + "' --out '" + (tmp / "base") + "'", tmp).status, 0);
  writeText(suite + "/paper_replication.yaml", text + "# an edit\n");
  const CommandResult edited = rcmsim("test '" + suite + "' --baseline '" + (tmp / "base") + "' --out '" +
                                          (tmp / "o3") + "'", tmp);
  EXPECT_EQ(edited.status, 0) << edited.out << edited.err;
  EXPECT_NE(edited.err.find("warning: " + suite + "/paper_replication.yaml: the baseline was made from another "
                                             "version of it (file hash "),
            std::string::npos)
      << edited.err;
  // the scenario renamed: its baseline is not found under the new name
  std::string renamed = text;
  renamed.replace(renamed.find("name: paper_replication"), 23, "name: renamed_case");
  writeText(suite + "/paper_replication.yaml", renamed);
  const CommandResult other = rcmsim("test '" + suite + "' --baseline '" + (tmp / "base") + "' --out '" +
                                         (tmp / "o4") + "'", tmp);
  EXPECT_EQ(other.status, 4) << other.out << other.err;
  EXPECT_NE(other.out.find("no baseline: "), std::string::npos) << other.out;
}

// a baseline is a contract: it holds what it compares, and says what it was made from
TEST(CliSuite, ABaselineWithNothingToCompareOrOfAnotherScenarioIsBadInput) {
  namespace fs = std::filesystem;
  ScratchDir tmp("suite_contract");
  fs::create_directories(tmp / "never");
  // a run that never reaches the insertion: its statistics would all be null
  writeText(tmp / "never/short.yaml",
            "name: short\nmode: kinematic\nduration: 0.05\npath:\n  points: [[0, 0, 0], [0, 0, "
            "-0.01]]\n");
  const CommandResult b = rcmsim("baseline '" + (tmp / "never") + "' --out '" + (tmp / "b1") + "'", tmp);
  EXPECT_EQ(b.status, 4) << b.out << b.err;
  EXPECT_NE(b.out.find("not stored: the run never reached the insertion"), std::string::npos) << b.out;
  EXPECT_FALSE(fs::exists(tmp / "b1/short/metrics.json"));
  const CommandResult allowed = rcmsim("baseline '" + (tmp / "never") + "' --allow-incomplete --out '" +
                                           (tmp / "b2") + "'", tmp);
  EXPECT_EQ(allowed.status, 0) << allowed.out << allowed.err;  // it has no expect to miss
  EXPECT_TRUE(fs::exists(tmp / "b2/short/metrics.json"));
  EXPECT_TRUE(fs::exists(tmp / "b2/short/baseline.json"));

  // a good baseline, then broken three ways: each is bad input (exit 2), naming the key
  const std::string suite = copyScenario(tmp, "suite", "");
  ASSERT_EQ(rcmsim("baseline '" + suite + "' --out '" + (tmp / "base") + "'", tmp).status, 0);
  const std::string metrics = tmp / "base/paper_replication/metrics.json";
  const std::string good = readFile(metrics);
  const auto test = [&]() {
    return rcmsim("test '" + suite + "' --baseline '" + (tmp / "base") + "' --out '" + (tmp / "out") + "'", tmp);
  };
  ASSERT_EQ(test().status, 0);
  // insertion: null (what a never-inserting run writes)
  std::string text = good;
  const auto ins = text.find("\"insertion\": {");
  const auto cmd = text.find("\"command\": {");
  ASSERT_NE(ins, std::string::npos);
  text.replace(ins, cmd - ins, "\"insertion\": null,\n  ");
  writeText(metrics, text);
  CommandResult t = test();
  EXPECT_EQ(t.status, 2) << t.out << t.err;
  EXPECT_NE(t.out.find("insertion.rcm_error_m.max is missing or null, but the run measures"),
            std::string::npos) << t.out;
  // a value that is not a number
  text = good;
  const auto max = text.find("\"max\": ", text.find("\"rcm_error_m\""));
  text.replace(max, text.find_first_of(",}\n", max) - max, "\"max\": \"abc\"");
  writeText(metrics, text);
  t = test();
  EXPECT_EQ(t.status, 2) << t.out << t.err;
  EXPECT_NE(t.out.find("insertion.rcm_error_m.max is 'abc', not a number"), std::string::npos) << t.out;
  // a baseline made from another scenario (its record says so)
  writeText(metrics, good);
  std::string id = readFile(tmp / "base/paper_replication/baseline.json");
  id.replace(id.find("\"mode\": \"kinematic\""), 19, "\"mode\": \"dynamic\"");
  writeText(tmp / "base/paper_replication/baseline.json", id);
  t = test();
  EXPECT_EQ(t.status, 2) << t.out << t.err;
  EXPECT_NE(t.out.find("made in mode dynamic, the scenario is kinematic"), std::string::npos) << t.out;
  // another version of the same file (a changed gain): named in a warning, still compared
  fs::remove(tmp / "base/paper_replication/baseline.json");
  t = test();
  EXPECT_EQ(t.status, 2) << t.out << t.err;
  EXPECT_NE(t.out.find("no baseline.json"), std::string::npos) << t.out;
}

TEST(CliSuite, BadPathsAndMissingBaselinesAreReported) {
  ScratchDir tmp("suite_bad");
  EXPECT_EQ(rcmsim("test '" + (tmp / "nothing_here") + "'", tmp).status, 2);
  EXPECT_EQ(rcmsim("test", tmp).status, 1);
  EXPECT_EQ(rcmsim("baseline '" + kScenarios + "default.yaml'", tmp).status, 1);  // no --out
  EXPECT_EQ(rcmsim("test '" + kScenarios + "default.yaml' --tolerance -1", tmp).status, 1);
  // a baseline folder without this scenario: the case fails and says so
  const std::string suite = copyScenario(tmp, "suite", "");
  std::filesystem::create_directories(tmp / "empty_base");
  const CommandResult t = rcmsim("test '" + suite + "' --baseline '" + (tmp / "empty_base") +
                                     "' --out '" + (tmp / "out") + "'",
                                 tmp);
  EXPECT_EQ(t.status, 4) << t.out << t.err;
  EXPECT_NE(t.out.find("no baseline"), std::string::npos) << t.out;
}

TEST(CliSuite, TheDriftExpectCatchesATooSlowAlignment) {
  ScratchDir tmp("suite_drift");
  // a kinematic joint-integrated circle: the first-order integration error grows until the
  // alignment task removes it, so a slow alignment lets the RCM error drift up
  const std::string scenario = R"(
name: drift_probe
mode: kinematic
kinematic: {integration: joint}
duration: 200
control: {period: 0.01, lambda: 20, approach_gain: 1.0, entry_alignment_gain: 1.0, beta: -5}
path: {type: circle, entry_depth: 0.01, radius: 0.004, turns: 2, points_per_turn: 64, corner_radius: 0.002}
expect: {rcm_drift_slope_max: 1.0e-6}
)";
  writeText(tmp / "drift.yaml", scenario);
  const CommandResult ok = rcmsim(
      "run '" + (tmp / "drift.yaml") + "' --quiet --no-plots --out '" + (tmp / "a") + "'", tmp);
  EXPECT_EQ(ok.status, 0) << ok.out << ok.err;
  const double slope =
      jsonNumber(readFile(tmp / "a/metrics.json"), "insertion.rcm_drift.slope_m_per_s");
  EXPECT_LT(slope, 1e-6);
  const CommandResult slow =
      rcmsim("run '" + (tmp / "drift.yaml") +
                 "' --quiet --no-plots --param control.lambda=0.5 --out '" + (tmp / "b") + "'",
             tmp);
  EXPECT_EQ(slow.status, 4) << slow.out << slow.err;
  EXPECT_NE(slow.err.find("rcm_drift_slope_max: measured"), std::string::npos) << slow.err;
  EXPECT_GT(jsonNumber(readFile(tmp / "b/metrics.json"), "insertion.rcm_drift.slope_m_per_s"),
            1e-6);
  // the ratio expect too: a bound below the slow run's measured ratio fails it, naming the key,
  // and one above passes
  const double ratio = jsonNumber(readFile(tmp / "b/metrics.json"), "insertion.rcm_drift.end_over_start");
  ASSERT_GT(ratio, 0.0);
  const auto withRatio = [&](double bound, const std::string& out) {
    return rcmsim("run '" + (tmp / "drift.yaml") + "' --quiet --no-plots --param control.lambda=0.5 --param "
                  "'expect={rcm_drift_ratio_max: " + std::to_string(bound) + "}' --out '" + (tmp / out) + "'",
                  tmp);
  };
  const CommandResult below = withRatio(0.9 * ratio, "c");
  EXPECT_EQ(below.status, 4) << below.err;
  EXPECT_NE(below.err.find("rcm_drift_ratio_max: measured"), std::string::npos) << below.err;
  EXPECT_EQ(withRatio(1.1 * ratio, "d").status, 0);
}

}  // namespace
}  // namespace rcmsim::testing
