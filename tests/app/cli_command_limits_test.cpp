// Command limits through whole runs: the recorded commands are checked by finite differences
// against Franka's published Panda limits, independently of the controller's own bookkeeping.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_test_util.hpp"

namespace rcmsim::testing {
namespace {

const std::string kScenarios = RCMSIM_SCENARIO_DIR "/";
// the oracle: the shipped URDF's velocity limits and Franka's acceleration and jerk limits
constexpr std::array<double, 7> kV = {2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61};
constexpr std::array<double, 7> kA = {15, 7.5, 10, 12.5, 15, 20, 20};
constexpr std::array<double, 7> kJ = {7500, 3750, 5000, 6250, 7500, 10000, 10000};

struct Recorded {
  std::vector<std::array<double, 7>> qd;
  std::vector<int> limited;
  std::vector<int> phase;
};

Recorded readCommands(const std::string& csv_path) {
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) header.push_back(f);
  }
  int first_qd = -1, col_limited = -1, col_phase = -1;
  for (int i = 0; i < static_cast<int>(header.size()); ++i) {
    if (header[i] == "qd_cmd1_rad_s") first_qd = i;
    if (header[i] == "limited") col_limited = i;
    if (header[i] == "phase") col_phase = i;
  }
  EXPECT_GE(first_qd, 0);
  EXPECT_GE(col_limited, 0);
  Recorded r;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string x;
    while (std::getline(ss, x, ',')) f.push_back(x);
    std::array<double, 7> qd{};
    for (int i = 0; i < 7; ++i) qd[i] = std::stod(f[first_qd + i]);
    r.qd.push_back(qd);
    r.limited.push_back(std::stoi(f[col_limited]));
    r.phase.push_back(std::stoi(f[col_phase]));
  }
  return r;
}

// largest ratios to the limits by finite differences from rest, at period dt
std::array<double, 3> ratios(const Recorded& r, double dt) {
  std::array<double, 3> m{0, 0, 0};
  std::array<double, 7> prev{}, a_prev{};
  for (const auto& qd : r.qd) {
    for (int i = 0; i < 7; ++i) {
      const double a = (qd[i] - prev[i]) / dt;
      const double j = (a - a_prev[i]) / dt;
      m[0] = std::max(m[0], std::abs(qd[i]) / kV[i]);
      m[1] = std::max(m[1], std::abs(a) / kA[i]);
      m[2] = std::max(m[2], std::abs(j) / kJ[i]);
      prev[i] = qd[i];
      a_prev[i] = a;
    }
  }
  return m;
}

TEST(CommandLimits, SharpCornersRunIsAdmissibleByFiniteDifferences) {
  ScratchDir tmp("limits_sharp");
  const std::string out = tmp / "out";
  const CommandResult r =
      runShipped("sharp_corners.yaml", "--quiet --no-plots", out, tmp);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const Recorded rec = readCommands(out + "/timeseries.csv");
  ASSERT_GT(rec.qd.size(), 30000u);
  const std::array<double, 3> m = ratios(rec, 0.001);
  std::printf("sharp_corners: velocity %.4f, acceleration %.4f, jerk %.4f of the limits\n", m[0],
              m[1], m[2]);
  EXPECT_LE(m[0], 1.0);
  EXPECT_LE(m[1], 1.0);
  EXPECT_LE(m[2], 1.0);
  // the run's own figures agree with the oracle's
  const std::string json = readFile(out + "/metrics.json");
  EXPECT_NEAR(jsonNumber(json, "command.max_acceleration_ratio"), m[1], 1e-9);
  EXPECT_NEAR(jsonNumber(json, "command.max_jerk_ratio"), m[2], 1e-9);
  EXPECT_NE(json.find("\"admissible\": true"), std::string::npos);
  long long limited = 0;
  for (int x : rec.limited) limited += x;
  EXPECT_EQ(static_cast<double>(limited), jsonNumber(json, "command.limited_steps"));
  // the path was followed to its end
  EXPECT_EQ(jsonNumber(json, "insertion.path_progress"), 1.0);
  // docs/command-limits.md: the settle steps after the path's end are recorded as phase 2 (the
  // CSV's last rows, one a step here), and are not insertion samples. The CSV's phase is the one
  // after each step's switch, so the step that reaches the path's end (the insertion's last
  // sample) reads 2 already: one more trailing row than settle steps.
  const double settle = jsonNumber(json, "command.settle_steps");
  EXPECT_GT(settle, 0.0);
  int trailing = 0, insertion = 0;
  for (std::size_t k = rec.phase.size(); k-- > 0 && rec.phase[k] == 2;) ++trailing;
  for (int p : rec.phase) insertion += p == 1;
  EXPECT_EQ(static_cast<double>(trailing), settle + 1.0);
  EXPECT_EQ(static_cast<double>(insertion) + 1.0, jsonNumber(json, "insertion.samples"));
}

// the safety net, when it acts, is counted per step in the CSV's `limited` column and in
// command.limited_steps, and what it lets through is still admissible (1 urad of joint noise
// makes it act on default.yaml with the paper's law: no joint filter, the full lateral path
// gain at the pivot; docs/disturbances.md)
TEST(CommandLimits, ASafetyNetThatActsIsCountedInTheCsvAndTheMetricsAndStaysAdmissible) {
  ScratchDir tmp("limits_net");
  const std::string out = tmp / "out";
  const CommandResult r = runShipped(
      "default.yaml", "--quiet --no-plots --max-time 14 --param sensing.joint_noise_std=1e-6 --param 'expect={}'"
      " --param sensing.joint_filter_cutoff=0 --param control.path_lever_max=0", out,
      tmp);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const Recorded rec = readCommands(out + "/timeseries.csv");
  long long limited = 0;
  for (int x : rec.limited) limited += x;
  const std::string json = readFile(out + "/metrics.json");
  std::printf("default.yaml, 1 urad joint noise, 14 s: the net acted on %lld steps\n", limited);
  EXPECT_GT(limited, 0);
  EXPECT_EQ(static_cast<double>(limited), jsonNumber(json, "command.limited_steps"));
  const std::array<double, 3> m = ratios(rec, 0.001);
  EXPECT_LE(m[0], 1.0);
  EXPECT_LE(m[1], 1.0);
  EXPECT_LE(m[2], 1.0);
  EXPECT_NE(json.find("\"admissible\": true"), std::string::npos);
}

TEST(CommandLimits, ReportModeMeasuresTheUnlimitedCommand) {
  ScratchDir tmp("limits_report");
  const std::string out = tmp / "out";
  // the first second of the default scenario without limits: the first command from rest
  // jumps to the velocity limit, and expect.admissible fails with exit 4
  const CommandResult r = runShipped(
      "default.yaml", "--quiet --no-plots --max-time 1 --param control.limits=report", out, tmp);
  EXPECT_EQ(r.status, 4) << r.out << r.err;
  EXPECT_NE(r.err.find("admissible: measured false"), std::string::npos) << r.err;
  const Recorded rec = readCommands(out + "/timeseries.csv");
  const std::array<double, 3> m = ratios(rec, 0.001);
  EXPECT_GT(m[1], 100.0);
  EXPECT_GT(m[2], 100.0);
  const std::string json = readFile(out + "/metrics.json");
  EXPECT_NEAR(jsonNumber(json, "command.max_jerk_ratio"), m[2], 1e-9 * m[2]);
  EXPECT_NE(json.find("\"admissible\": false"), std::string::npos);
  EXPECT_NE(json.find("\"limits\": \"report\""), std::string::npos);
}

TEST(CommandLimits, WatchdogStopBringsTheArmToRestWithinTheLimits) {
  ScratchDir tmp("limits_watchdog");
  const std::string out = tmp / "out";
  // a watchdog limit the insertion is bound to exceed: exit 3, then a controlled stop
  const CommandResult r = runShipped(
      "sharp_corners.yaml", "--quiet --no-plots --param watchdog.rcm_error_limit=3e-6", out, tmp);
  ASSERT_EQ(r.status, 3) << r.out << r.err;
  const std::string json = readFile(out + "/metrics.json");
  EXPECT_GT(jsonNumber(json, "command.stop_steps"), 0.0);
  // docs/command-limits.md: a controlled stop of at most 2 s (2000 periods of 1 ms)
  EXPECT_LE(jsonNumber(json, "command.stop_steps"), 2000.0);
  const Recorded rec = readCommands(out + "/timeseries.csv");
  const std::array<double, 3> m = ratios(rec, 0.001);
  EXPECT_LE(m[1], 1.0);
  EXPECT_LE(m[2], 1.0);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(rec.qd.back()[i], 0.0) << "joint " << i;
}

TEST(CommandLimits, BadLimitsAreRefusedBeforeAnythingRuns) {
  ScratchDir tmp("limits_bad");
  const std::string out = tmp / "out";
  const CommandResult r =
      runShipped("default.yaml", "--quiet --param 'robot.limits.jerk=[1, 2, 3]'", out, tmp);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("robot.limits.jerk"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("expected one value per arm joint (6 or 7), got 3"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/metrics.json"));
}

}  // namespace
}  // namespace rcmsim::testing
