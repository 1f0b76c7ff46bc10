// Every shipped scenario against a baseline of itself: `rcmsim baseline` then `rcmsim test` at
// tolerance 0 pass (the same binary gives the same bits). Whole runs of the shipped scenarios:
// label "scenario", left out of the sanitizer tree like the other ones.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>

#include "rcmsim/run/json_reader.hpp"

#include "cli_test_util.hpp"

namespace rcmsim::testing {
namespace {

const std::string kScenarios = RCMSIM_SCENARIO_DIR "/";

int countOf(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

// the expect band of a shipped file, and the figure its comment says was measured
struct Band {
  std::string file, key;
  double band{0.0}, measured{0.0};
};

std::vector<Band> shippedBands() {
  std::vector<Band> out;
  const std::regex line_re("^  ([a-z_]+):\\s*([0-9.eE+-]+)\\s*#.*measured ([0-9.eE+-]+)");
  for (const auto& entry : std::filesystem::directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".yaml") continue;
    std::istringstream in(readFile(entry.path().string()));
    bool in_expect = false;
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("expect:", 0) == 0) {
        in_expect = true;
        continue;
      }
      if (!line.empty() && line[0] != ' ' && line[0] != '#') in_expect = false;
      std::smatch m;
      if (in_expect && std::regex_search(line, m, line_re)) {
        out.push_back({entry.path().filename().string(), m[1].str(), std::stod(m[2].str()), std::stod(m[3].str())});
      }
    }
  }
  return out;
}

// the metrics.json key path of an expect key (docs/scenario-format.md)
const std::map<std::string, std::string>& expectMetric() {
  static const std::map<std::string, std::string> m = {
      {"rcm_error_max", "insertion.rcm_error_m.max"},        {"rcm_error_rms", "insertion.rcm_error_m.rms"},
      {"path_error_rms", "insertion.path_error_m.rms"},      {"path_error_std", "insertion.path_error_m.std"},
      {"rcm_error_trocar_max", "insertion.rcm_error_trocar_m.max"},
      {"trocar_force_max", "insertion.trocar_force_n.max"},
      {"clearance_min", "clearance.min_m"},
  };
  return m;
}

// docs/scenario-format.md: every band of a shipped file is at most 1.5 times the figure its
// comment gives, and at least that figure; the figure is what the run measures now (within
// the comment's 3 digits). Loose bands let a 58 % regression of helix's RCM max through.
TEST(CliSuite, ShippedExpectBandsAreAtMostOneAndAHalfTimesTheMeasuredFigure) {  // and no safety net
  ScratchDir tmp("suite_bands");
  const CommandResult b = rcmsim("baseline '" + kScenarios + "' --jobs 2 --out '" + (tmp / "base") + "'", tmp);
  ASSERT_EQ(b.status, 0) << b.out << b.err;
  const std::vector<Band> bands = shippedBands();
  EXPECT_GE(bands.size(), 35u);
  for (const Band& band : bands) {
    SCOPED_TRACE(band.file + ": expect." + band.key);
    if (band.key == "clearance_min") {
      // a least value: at least two thirds of the figure, and not above it
      EXPECT_GE(band.band * 1.5, band.measured * (1.0 - 1e-12));
      EXPECT_LE(band.band, band.measured);
    } else {
      EXPECT_LE(band.band, 1.5 * band.measured * (1.0 + 1e-12));
      EXPECT_GE(band.band, band.measured);
    }
    ASSERT_EQ(expectMetric().count(band.key), 1u) << "a band of a metric this test does not know";
    // the case's folder is the scenario's name
    const std::string text = readFile(kScenarios + band.file);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(text, m, std::regex("\nname:\\s*([A-Za-z0-9_.-]+)")));
    const std::string metrics = tmp / ("base/" + m[1].str() + "/metrics.json");
    const std::optional<double> now = run::FlatJson::readFile(metrics).number(expectMetric().at(band.key));
    ASSERT_TRUE(now.has_value()) << metrics;
    EXPECT_NEAR(band.measured / *now, 1.0, 0.005) << "the comment's figure is not what the run measures";
  }
  // docs/command-limits.md: on every shipped scenario the safety net acts on no step and no
  // controlled stop is needed; the command is admissible
  int runs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(tmp / "base")) {
    const std::string metrics = (entry.path() / "metrics.json").string();
    if (!std::filesystem::exists(metrics)) continue;
    SCOPED_TRACE(metrics);
    const run::FlatJson json = run::FlatJson::readFile(metrics);
    EXPECT_EQ(json.number("command.limited_steps"), std::optional<double>(0.0));
    EXPECT_EQ(json.number("command.stop_steps"), std::optional<double>(0.0));
    EXPECT_EQ(json.text("command.admissible"), std::optional<std::string>("true"));
    ++runs;
  }
  EXPECT_EQ(runs, 14);
}

TEST(CliSuite, ShippedScenariosPassAgainstTheirOwnBaseline) {
  ScratchDir tmp("suite_shipped");
  const CommandResult b =
      rcmsim("baseline '" + kScenarios + "' --jobs 2 --out '" + (tmp / "base") + "'", tmp);
  ASSERT_EQ(b.status, 0) << b.out << b.err;
  const CommandResult t = rcmsim("test '" + kScenarios + "' --jobs 2 --tolerance 0 --baseline '" +
                                     (tmp / "base") + "' --junit '" + (tmp / "r.xml") +
                                     "' --out '" + (tmp / "out") + "'",
                                 tmp);
  ASSERT_EQ(t.status, 0) << t.out << t.err;
  const std::string x = readFile(tmp / "r.xml");
  const int cases = countOf(x, "<testcase ");
  EXPECT_GE(cases, 9);
  EXPECT_NE(x.find("tests=\"" + std::to_string(cases) + "\" failures=\"0\""), std::string::npos);
  EXPECT_NE(t.out.find(std::to_string(cases) + " cases, " + std::to_string(cases) + " passed"),
            std::string::npos)
      << t.out;
}

}  // namespace
}  // namespace rcmsim::testing
