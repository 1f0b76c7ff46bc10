// `rcmsim test` and `rcmsim baseline` through the command line, and the drift expect keys.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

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
}

}  // namespace
}  // namespace rcmsim::testing
