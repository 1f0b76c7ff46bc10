// Bad input through the command line: exit 2, one error line naming the file and key, and no
// output folder. The fixtures are the scenario loader's (tests/scenario/bad).
#include <gtest/gtest.h>

#include <algorithm>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_test_util.hpp"

namespace rcmsim::testing {
namespace {

const std::string kBad = RCMSIM_TEST_DIR "/scenario/bad/";
const std::string kScenarios = RCMSIM_SCENARIO_DIR "/";

struct BadCase {
  std::string file;
  std::string key;  // must appear in the message
};

class CliBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliBadInput, ExitTwoOneLineNoOutput) {
  const BadCase& c = GetParam();
  ScratchDir tmp("bad_" + std::filesystem::path(c.file).stem().string());
  const std::string out = tmp / "out";
  const CommandResult r = rcmsim("run '" + kBad + c.file + "' --quiet --out '" + out + "'", tmp);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(c.file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(c.key), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << "output folder created for bad input";
  // validate agrees
  const CommandResult v = rcmsim("validate '" + kBad + c.file + "'", tmp);
  EXPECT_EQ(v.status, 2);
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, CliBadInput,
    ::testing::Values(BadCase{"unknown_key.yaml", "unknown key"}, BadCase{"typo_lambda.yaml", "did you mean 'lambda'"},
                      BadCase{"wrong_type.yaml", "trocar.stiffness"},
                      BadCase{"negative_stiffness.yaml", "trocar.stiffness"},
                      BadCase{"empty_path.yaml", "path"}, BadCase{"repeated_points.yaml", "path.points"},
                      BadCase{"nan_value.yaml", "nan"}, BadCase{"joint_out_of_limits.yaml", "robot.initial_q"},
                      BadCase{"unknown_mode.yaml", "mode"}, BadCase{"point_outside.yaml", "path.points"},
                      BadCase{"unreachable_trocar.yaml", "trocar.position"},
                      BadCase{"syntax_error.yaml", "YAML"}, BadCase{"not_at_incision.yaml", "path.points[0]"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      return std::filesystem::path(info.param.file).stem().string();
    });

TEST(CliBadInput, MissingFile) {
  ScratchDir tmp("bad_missing");
  const std::string out = tmp / "out";
  const CommandResult r = rcmsim("run '" + kBad + "does_not_exist.yaml' --out '" + out + "'", tmp);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("does_not_exist.yaml"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliBadInput, BadParamOverrideNamesKey) {
  ScratchDir tmp("bad_param");
  const std::string out = tmp / "out";
  const CommandResult r =
      rcmsim("run '" + kScenarios + "paper_replication.yaml' --param control.beta=3 --out '" + out + "'", tmp);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("control.beta"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliBadInput, UnwritableOutputFolder) {
  ScratchDir tmp("bad_outdir");
  const CommandResult r = rcmsim("run '" + kScenarios + "paper_replication.yaml' --out /proc/rcmsim_out", tmp);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("/proc"), std::string::npos) << r.err;
}

TEST(CliBadInput, OddFrameSizeIsRejectedBeforeTheRun) {
  ScratchDir tmp("bad_odd");
  const std::string out = tmp / "out";
  const CommandResult r = rcmsim(
      "run '" + kScenarios + "paper_replication.yaml' --video --param output.width=641 --out '" + out + "'", tmp);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("output.width"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliBadInput, UnknownCameraIsRejectedBeforeTheRun) {
  ScratchDir tmp("bad_camera");
  const std::string out = tmp / "out";
  const CommandResult r = rcmsim(
      "run '" + kScenarios + "paper_replication.yaml' --video --param output.camera=sideways --out '" + out + "'", tmp);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("output.camera"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliBadInput, MissingFfmpegIsRejectedBeforeTheRun) {
  ScratchDir tmp("bad_ffmpeg");
  const std::string out = tmp / "out";
  const CommandResult r = runShell(std::string("PATH=/nonexistent '") + RCMSIM_BINARY + "' run '" + kScenarios +
                                       "paper_replication.yaml' --video --no-plots --out '" + out + "'",
                                   tmp);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("ffmpeg"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliBadInput, MissingGnuplotIsRejectedBeforeTheRunUnlessPlotsAreOff) {
  ScratchDir tmp("bad_gnuplot");
  const std::string out = tmp / "out";
  const std::string run = std::string("PATH=/nonexistent '") + RCMSIM_BINARY + "' run '" + kScenarios +
                          "paper_replication.yaml' --quiet --out '" + out + "'";
  CommandResult r = runShell(run, tmp);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("output.plots: gnuplot not found in PATH (install the Debian package gnuplot-nox"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  r = runShell(run + " --no-plots", tmp);
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST(CliBadInput, MalformedUrdfOrMjcfGivesOneLineNamingTheFile) {
  ScratchDir tmp("bad_models");
  const std::string models = tmp / "models";
  std::filesystem::create_directories(models);
  for (const char* f : {"arm.urdf", "world.xml.in"}) {
    std::filesystem::copy_file(std::string(RCMSIM_MODEL_DIR) + "/" + f, models + "/" + f);
  }
  const std::string run = "run '" + kScenarios + "default.yaml' --quiet --model-dir '" + models + "' --out '" + (tmp / "out") + "'";
  {
    std::ofstream(models + "/arm.urdf") << "<robot name='x'><link name='a'>";  // truncated XML
    const CommandResult r = rcmsim(run, tmp);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("arm.urdf"), std::string::npos) << r.err;
  }
  std::filesystem::copy_file(std::string(RCMSIM_MODEL_DIR) + "/arm.urdf", models + "/arm.urdf",
                             std::filesystem::copy_options::overwrite_existing);
  {
    std::ofstream(models + "/world.xml.in") << "<mujoco><worldbody><geom type='nope'/></worldbody></mujoco>";
    const CommandResult r = rcmsim(run, tmp);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("world.xml.in"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(tmp / "out"));
}

TEST(CliBadInput, LegalButUnlikelyGeometryIsWarnedOfAndStillRuns) {
  ScratchDir tmp("geometry_warnings");
  const std::string scenario = "'" + kScenarios + "default.yaml'";
  // a path that runs 9 cm across the tissue: past the 8 cm the plate reaches
  const CommandResult wide = rcmsim("validate " + scenario +
                                        " --param 'path.corner_radius=0' --param "
                                        "'path.points=[[0, 0, 0], [0, 0, -0.01], [0.09, 0, -0.02]]'",
                                    tmp);
  EXPECT_EQ(wide.status, 0) << wide.err;
  EXPECT_NE(wide.err.find("warning: path.points[2]: the path reaches 0.09 m across the tissue"),
            std::string::npos) << wide.err;
  // with a patient: a path that leaves the abdomen through its curved side (20 mm below the top
  // the dome is 88 mm wide each way in x), and none for the shipped abdomen
  const CommandResult out_of_body = rcmsim(
      "validate '" + kScenarios + "abdomen.yaml' --param 'path.corner_radius=0' --param "
      "'path.points=[[0, 0, 0], [0, 0, -0.01], [0.1, 0, -0.02]]'", tmp);
  EXPECT_EQ(out_of_body.status, 0) << out_of_body.err;
  EXPECT_NE(out_of_body.err.find("warning: path.points[2]: the path leaves the patient's abdomen"),
            std::string::npos) << out_of_body.err;
  const CommandResult in_body = rcmsim("validate '" + kScenarios + "abdomen.yaml'", tmp);
  EXPECT_EQ(in_body.status, 0) << in_body.err;
  EXPECT_EQ(in_body.err.find("warning"), std::string::npos) << in_body.err;
  // the incision below the arm's base
  const CommandResult low = rcmsim("validate " + scenario +
                                       " --param 'robot.base_pose={xyz: [0, 0, 0.3], rpy: [0, 0, 0]}'",
                                   tmp);
  EXPECT_EQ(low.status, 0) << low.err;
  EXPECT_NE(low.err.find("warning: trocar.position: the incision point is 0.05 m below the arm's base"),
            std::string::npos) << low.err;
  // the shipped default has neither
  const CommandResult plain = rcmsim("validate " + scenario, tmp);
  EXPECT_EQ(plain.err.find("warning"), std::string::npos) << plain.err;
}

TEST(CliUsage, UnknownCommandAndOptionExitOne) {
  ScratchDir tmp("usage");
  EXPECT_EQ(rcmsim("frobnicate", tmp).status, 1);
  EXPECT_EQ(rcmsim("run '" + kScenarios + "default.yaml' --frob", tmp).status, 1);
  const CommandResult h = rcmsim("--help", tmp);
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("Exit status"), std::string::npos);
}

TEST(CliUsage, EmptyRepeatedAndOutOfRangeOptionValuesExitOneNamingTheOption) {
  ScratchDir tmp("usage_values");
  const std::string scenario = "'" + kScenarios + "default.yaml'";
  struct Case {
    std::string args, words;
  };
  const std::vector<Case> cases = {
      {"test " + scenario + " --junit ''", "--junit needs a value, got ''"},
      {"test " + scenario + " --baseline " + (tmp / "b") + " --tolerance=", "--tolerance needs a value"},
      {"run " + scenario + " --out ''", "--out needs a value, got ''"},
      {"compare " + scenario + " --out " + (tmp / "c") + " --methods task_priority,",
       "--methods: 'task_priority,' has an empty name"},
      {"compare " + scenario + " --out " + (tmp / "c") + " --methods ,weighted", "has an empty name"},
      {"run " + scenario + " --param control.beta=-5 --param control.beta=-6 --out " + (tmp / "r"),
       "--param control.beta given twice ('-5' and '-6')"},
      {"sweep-plot " + (tmp / "none.csv") + " --metric rcm_error_max_m --out " + (tmp / "h.png") +
           " --width 1",
       "--width: 1 must be in [300, 4096] px"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const CommandResult r = rcmsim(c.args, tmp);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find(c.words), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(tmp / "r"));
  EXPECT_FALSE(std::filesystem::exists(tmp / "c"));
}

}  // namespace
}  // namespace rcmsim::testing
