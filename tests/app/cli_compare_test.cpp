// `rcmsim compare` and `control.method`, driven through the binary as a user would.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "cli_test_util.hpp"
#include "rcmsim/app/csv_record.hpp"
#include "rcmsim/run/json_reader.hpp"

namespace rcmsim::testing {
namespace {

const std::string kScenarios = RCMSIM_SCENARIO_DIR;

// compare.csv as rows of column -> text
std::vector<std::map<std::string, std::string>> readCompareCsv(const std::string& path) {
  std::istringstream in(readFile(path));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header, fields;
  EXPECT_TRUE(app::splitCsvRecord(line, header));
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    EXPECT_TRUE(app::splitCsvRecord(line, fields));
    EXPECT_EQ(fields.size(), header.size()) << line;
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

double num(const std::map<std::string, std::string>& row, const std::string& key) {
  const auto it = row.find(key);
  if (it == row.end() || it->second.empty()) return std::nan("");
  return std::strtod(it->second.c_str(), nullptr);
}

TEST(CliCompare, DefaultScenarioWritesEveryFileAndItsRowsEqualSeparateRuns) {
  ScratchDir scratch("compare_default");
  const std::string dir = scratch / "cmp";
  const CommandResult c = rcmsim("compare '" + kScenarios + "/default.yaml' --out '" + dir +
                                     "' --jobs 2 --quiet --no-expect",
                                 scratch);
  ASSERT_EQ(c.status, 0) << c.err;
  const std::vector<std::string> methods = {"task_priority", "augmented_jacobian", "weighted"};
  for (const char* f : {"compare.csv", "compare.md", "compare_errors.png"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(dir + "/" + f)) << f;
  }
  const auto rows = readCompareCsv(dir + "/compare.csv");
  ASSERT_EQ(rows.size(), methods.size());
  const std::string md = readFile(dir + "/compare.md");
  for (std::size_t i = 0; i < methods.size(); ++i) {
    const std::string& m = methods[i];
    SCOPED_TRACE(m);
    EXPECT_EQ(rows[i].at("method"), m);
    EXPECT_EQ(rows[i].at("status"), "0");
    EXPECT_NE(md.find("| " + m + " | 0 |"), std::string::npos);
    for (const char* f : {"metrics.json", "timeseries.csv", "errors.png", "path.png"}) {
      EXPECT_TRUE(std::filesystem::is_regular_file(dir + "/" + m + "/" + f)) << f;
    }
    // each method's folder is what `run` writes (app::RunFolder): the scenario as run and the report
    for (const char* f : {"scenario.yaml", "report.html"}) {
      EXPECT_TRUE(std::filesystem::is_regular_file(dir + "/" + m + "/" + f)) << f;
    }
    EXPECT_NE(readFile(dir + "/" + m + "/scenario.yaml").find("method: " + m), std::string::npos);
    // the same method run on its own: the same time series, byte for byte, and the same row
    const std::string solo = scratch / ("solo_" + m);
    const CommandResult r = runShipped("default.yaml", "--quiet --no-plots --param control.method=" + m, solo, scratch);
    ASSERT_TRUE(r.status == 0 || r.status == 4) << r.err;
    EXPECT_EQ(readFile(solo + "/timeseries.csv"), readFile(dir + "/" + m + "/timeseries.csv"));
    const run::FlatJson j = run::FlatJson::readFile(solo + "/metrics.json");
    EXPECT_EQ(j.text("controller").value_or(""), m);
    const std::map<std::string, std::string> keys = {
        {"sim_time_s", "sim_time_s"},
        {"approach_duration_s", "approach.duration_s"},
        {"insertion_duration_s", "insertion.duration_s"},
        {"path_progress", "insertion.path_progress"},
        {"rcm_error_max_m", "insertion.rcm_error_m.max"},
        {"rcm_error_rms_m", "insertion.rcm_error_m.rms"},
        {"path_error_rms_m", "insertion.path_error_m.rms"},
        {"path_error_max_m", "insertion.path_error_m.max"},
        {"trocar_force_max_n", "insertion.trocar_force_n.max"},
        {"max_velocity_ratio", "command.max_velocity_ratio"},
        {"max_acceleration_ratio", "command.max_acceleration_ratio"},
        {"max_jerk_ratio", "command.max_jerk_ratio"},
        {"limited_steps", "command.limited_steps"}};
    for (const auto& [column, key] : keys) {
      ASSERT_TRUE(j.number(key).has_value()) << key;
      EXPECT_EQ(num(rows[i], column), *j.number(key)) << column;
    }
    EXPECT_EQ(rows[i].at("admissible"), "true");
    EXPECT_GT(num(rows[i], "controller_us_per_step"), 0.0);
  }
  // the three laws are really different controllers
  EXPECT_NE(rows[0].at("rcm_error_max_m"), rows[1].at("rcm_error_max_m"));
  EXPECT_NE(rows[0].at("rcm_error_max_m"), rows[2].at("rcm_error_max_m"));
}

TEST(CliCompare, AFailedMethodGivesExit4AndItsStatusIsTheExitOfItsOwnRun) {
  ScratchDir scratch("compare_fail");
  const std::string dir = scratch / "cmp";
  // 11 s ends inside the insertion: default.yaml's path_progress_min fails for both
  const CommandResult c = rcmsim("compare '" + kScenarios + "/default.yaml' --out '" + dir +
                                     "' --methods weighted,task_priority --max-time 11 --no-plots --quiet",
                                 scratch);
  EXPECT_EQ(c.status, 4);
  EXPECT_NE(c.err.find("2 of 2 methods failed; first: weighted (status 4): expect."), std::string::npos)
      << c.err;
  EXPECT_NE(c.err.find("path_progress_min"), std::string::npos) << c.err;
  const auto rows = readCompareCsv(dir + "/compare.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("method"), "weighted");
  const CommandResult r =
      runShipped("default.yaml", "--quiet --no-plots --max-time 11 --param control.method=weighted",
                 scratch / "solo", scratch);
  EXPECT_EQ(rows[0].at("status"), std::to_string(r.status));
  EXPECT_FALSE(std::filesystem::exists(dir + "/compare_errors.png"));  // --no-plots
}

// sharp_corners in kinematic mode isolates the law from the arm's dynamics (in the dynamic
// plant the servos' tracking error dominates every method's RCM error; docs/controllers.md)
TEST(CliCompare, TaskPriorityKeepsTheRcmAtLeastAsWellAsWeightedOnADemandingPath) {
  ScratchDir scratch("compare_order");
  const std::string dir = scratch / "cmp";
  const CommandResult c = rcmsim("compare '" + kScenarios + "/sharp_corners.yaml' --out '" + dir +
                                     "' --methods task_priority,weighted --param mode=kinematic "
                                     "--no-plots --no-expect --quiet",
                                 scratch);
  ASSERT_EQ(c.status, 0) << c.err;
  const auto rows = readCompareCsv(dir + "/compare.csv");
  ASSERT_EQ(rows.size(), 2u);
  const double tp = num(rows[0], "rcm_error_max_m"), w = num(rows[1], "rcm_error_max_m");
  std::printf("sharp_corners, kinematic: RCM max task_priority %.3g m, weighted %.3g m\n", tp, w);
  EXPECT_LE(tp, w);
  EXPECT_EQ(num(rows[0], "path_progress"), 1.0);
  EXPECT_EQ(num(rows[1], "path_progress"), 1.0);
}

TEST(CliCompare, RaisingTheRcmWeightLowersTheRcmErrorMonotonically) {
  ScratchDir scratch("compare_weights");
  double last = std::numeric_limits<double>::infinity();
  for (const char* w : {"1", "3", "10", "30"}) {
    const std::string out = scratch / (std::string("w") + w);
    const CommandResult r = runShipped(
        "sharp_corners.yaml",
        std::string("--quiet --no-plots --param mode=kinematic --param control.method=weighted "
                    "--param control.weighted.w_rcm=") + w,
        out, scratch);
    ASSERT_TRUE(r.status == 0 || r.status == 4) << r.err;
    const double rcm = jsonNumber(readFile(out + "/metrics.json"), "insertion.rcm_error_m.max");
    std::printf("w_rcm %s: RCM max %.3g m\n", w, rcm);
    // soft priority: the conflict's share of the error falls about as 1/w_rcm^2
    EXPECT_LT(rcm, last / 3.0) << "w_rcm " << w;
    last = rcm;
  }
}

TEST(CliCompare, BadMethodsAndKeysAreNamed) {
  ScratchDir scratch("compare_bad");
  const std::string sc = "'" + kScenarios + "/default.yaml'";
  CommandResult r = rcmsim("compare " + sc + " --out '" + (scratch / "a") + "' --methods task_priority,pid", scratch);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--methods: unknown method 'pid'"), std::string::npos) << r.err;
  r = rcmsim("compare " + sc + " --out '" + (scratch / "a") + "' --methods weighted,weighted", scratch);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("listed twice"), std::string::npos) << r.err;
  r = rcmsim("compare " + sc + " --out '" + (scratch / "a") + "' --param control.method=weighted", scratch);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("use --methods"), std::string::npos) << r.err;
  r = rcmsim("compare " + sc, scratch);
  EXPECT_EQ(r.status, 1);
  EXPECT_FALSE(std::filesystem::exists(scratch / "a"));
  // bad keys in a run: exit 2, the key named
  r = rcmsim("validate " + sc + " --param control.method=pid", scratch);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("control.method"), std::string::npos) << r.err;
  r = rcmsim("validate " + sc + " --param control.weighted.w_rcm=-1", scratch);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("control.weighted.w_rcm"), std::string::npos) << r.err;
  r = rcmsim("validate " + sc + " --param control.augmented.k_rcm=3000", scratch);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("control.augmented.k_rcm"), std::string::npos) << r.err;
  r = rcmsim("validate " + sc + " --param control.augmented.gain=3", scratch);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("control.augmented.gain"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace rcmsim::testing
