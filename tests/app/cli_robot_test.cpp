// Other arms through the command line: the shipped iiwa14 and UR5e scenarios, the awkward URDFs
// of tests/description/urdf/ run as a user's would, the broken ones refused, info and
// export-mjcf.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <string>

#include "cli_test_util.hpp"
#include "rcmsim/sim/world_loader.hpp"

namespace rcmsim::testing {
namespace {

const std::string kFixtures = std::string(RCMSIM_TEST_DIR) + "/description/urdf/";

// a scenario for `urdf` over a short straight path, the trocar where the small test arms reach
std::string writeScenario(const ScratchDir& tmp, const std::string& name, const std::string& urdf,
                          const std::string& robot_extra = "", const std::string& trocar = "[0.4, 0.0, 0.1]") {
  const std::string path = tmp / (name + ".yaml");
  std::ofstream(path) << "name: " << name << "\nmode: dynamic\nduration: 60\n"
                      << "robot:\n  urdf: " << urdf << "\n" << robot_extra << "trocar:\n  position: " << trocar
                      << "\npath:\n  points: [[0, 0, 0], [0, 0, -0.006], [0.002, 0, -0.012]]\n"
                      << "output:\n  plots: false\n";
  return path;
}

std::string csvHeader(const std::string& csv) { return csv.substr(0, csv.find('\n')); }

TEST(CliRobot, ShippedArmsWriteTheirJointColumnsAndRobotInTheMetrics) {
  ScratchDir tmp("robot_shipped");
  for (const auto& [file, dof, tip] : {std::tuple<std::string, int, std::string>{"ur5e.yaml", 6, "flange"},
                                       {"iiwa14.yaml", 7, "iiwa_link_ee"}}) {
    SCOPED_TRACE(file);
    const std::string out = tmp / file;
    const CommandResult r = runShipped(file, "--quiet --no-plots", out, tmp);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string csv = readFile(out + "/timeseries.csv");
    const std::string h = csvHeader(csv);
    // every row as wide as the header
    const std::string row = csv.substr(h.size() + 1, csv.find('\n', h.size() + 1) - h.size() - 1);
    EXPECT_EQ(std::count(row.begin(), row.end(), ','), std::count(h.begin(), h.end(), ',')) << row;
    EXPECT_NE(h.find(",q" + std::to_string(dof) + "_rad,"), std::string::npos) << h;
    EXPECT_EQ(h.find(",q" + std::to_string(dof + 1) + "_rad,"), std::string::npos) << h;
    EXPECT_NE(h.find(",qd_cmd" + std::to_string(dof) + "_rad_s,"), std::string::npos) << h;
    const std::string json = readFile(out + "/metrics.json");
    EXPECT_EQ(jsonNumber(json, "robot.dof"), dof) << json;
    EXPECT_NE(json.find("\"tip_link\": \"" + tip + "\""), std::string::npos) << json;
  }
}

TEST(CliRobot, AwkwardButLegalUrdfsLoadAndRun) {
  ScratchDir tmp("robot_awkward");
  struct Case {
    std::string urdf, extra, warning;
  };
  const std::vector<Case> cases = {
      {"awkward_order.urdf", "  tip_link: tool0\n", ""},
      {"awkward_extras.urdf", "  tip_link: flange\n", ""},
      {"awkward_inertia.urdf", "", "has no mass in the URDF"},
      // its zero wrist lines up joints 2, 3, 4 and 6 (no lateral offsets): initial_q: auto
      // finds a start away from that singularity by itself, on a lifted base (at the other
      // cases' trocar every pose with the tool along the normal is singular or out of reach)
      {"awkward_meshes.urdf",
       "  base_pose: {xyz: [0, 0, 0.3], rpy: [0, 0, 0]}\n"
       "  initial_q: auto\n",
       "missing.stl' of link 'link2' was not found; a capsule along the link stands in"},
      {"branching_gripper.urdf", "  tip_link: hand\n", "is off the chain"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.urdf);
    const std::string yaml = writeScenario(tmp, c.urdf.substr(0, c.urdf.find('.')), kFixtures + c.urdf, c.extra,
                                           c.urdf == "awkward_meshes.urdf" ? "[0.31477, 0, 0.2107]" : "[0.4, 0.0, 0.1]");
    const std::string out = tmp / (c.urdf + ".out");
    const CommandResult r = rcmsim("run '" + yaml + "' --quiet --out '" + out + "'", tmp);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(out + "/metrics.json"));
    if (!c.warning.empty()) {
      EXPECT_NE(r.err.find(c.warning), std::string::npos) << r.err;
    }
    // a warning, never an error
    EXPECT_EQ(r.err.find("error"), std::string::npos) << r.err;
    const std::string json = readFile(out + "/metrics.json");
    EXPECT_GE(jsonNumber(json, "path_progress"), 0.99) << json;
  }
}

TEST(CliRobot, BrokenUrdfsExitTwoWithOneLineNamingFileAndElement) {
  ScratchDir tmp("robot_bad");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"bad_no_chain.urdf", "no chain of moving joints"},
      {"bad_branch.urdf", "set robot.tip_link"},
      {"bad_five_joints.urdf", "5 moving joints"},
      {"bad_prismatic.urdf", "joint 'joint4' is prismatic"},
      {"bad_cycle.urdf", "link 'link3' is the child of two joints"},
      {"bad_nan.urdf", "joint 'joint4'"},
      {"bad_not_xml.urdf", "not a valid URDF"},
  };
  for (const auto& [file, element] : cases) {
    SCOPED_TRACE(file);
    const std::string yaml = writeScenario(tmp, file.substr(0, file.find('.')), kFixtures + file);
    const std::string out = tmp / (file + ".out");
    const CommandResult r = rcmsim("run '" + yaml + "' --quiet --out '" + out + "'", tmp);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(kFixtures + file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(element), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out + "/metrics.json"));
  }
  // a missing URDF, and a per-joint list that does not fit the arm
  const std::string none = writeScenario(tmp, "none", tmp / "no_such.urdf");
  CommandResult r = rcmsim("validate '" + none + "'", tmp);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no_such.urdf"), std::string::npos) << r.err;
  const std::string six = writeScenario(tmp, "six", std::string(RCMSIM_MODEL_DIR) + "/iiwa14.urdf",
                                        "  initial_q: [0, 0, 0, 0, 0, 0]\n", "[0.55, 0.0, 0.25]");
  r = rcmsim("validate '" + six + "'", tmp);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("robot.initial_q: 6 values, expected one per joint"), std::string::npos) << r.err;
}

TEST(CliRobot, InitialQAutoIsDeterministicAndSaysWhyWhenNoneIsFound) {
  ScratchDir tmp("robot_auto");
  const std::string yaml = writeScenario(tmp, "auto", std::string(RCMSIM_MODEL_DIR) + "/ur5e.urdf", "",
                                         "[0.5, 0.1, 0.2]");
  const CommandResult a = rcmsim("info '" + yaml + "'", tmp);
  const CommandResult b = rcmsim("info '" + yaml + "'", tmp);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out.find("initial q: ["), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("(auto: tip "), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("chain: base_link -> flange, 6 moving joints"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("shoulder_pan_joint"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("reach: "), std::string::npos) << a.out;
  // the tip 45 mm above the incision (the middle of the 30-60 mm band), the tool along -normal
  EXPECT_NE(a.out.find("tip 45 mm above"), std::string::npos) << a.out;
  // a trocar out of reach: exit 2 with the reason
  const std::string far = writeScenario(tmp, "far", std::string(RCMSIM_MODEL_DIR) + "/ur5e.urdf", "",
                                        "[0.95, 0.0, 0.1]");
  const CommandResult r = rcmsim("validate '" + far + "'", tmp);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("robot.initial_q: auto: no configuration puts the tool tip 30 to 60 mm above the incision"),
            std::string::npos)
      << r.err;
}

TEST(CliRobot, ExportMjcfWritesAWorldMujocoLoadsFromTheFileAlone) {
  ScratchDir tmp("robot_export");
  const std::string yaml = writeScenario(tmp, "meshes", kFixtures + "awkward_meshes.urdf",
                                         "  base_pose: {xyz: [0, 0, 0.3], rpy: [0, 0, 0]}\n"
                                         "  initial_q: [0, 0.3, 1.0, 1.8415926535897931, 1.5707963267948966, 0]\n",
                                         "[0.31477, 0, 0.2107]");
  const std::string xml = tmp / "world.xml";
  const CommandResult r = rcmsim("export-mjcf '" + yaml + "' --out '" + xml + "'", tmp);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = readFile(xml);
  EXPECT_EQ(text.find("${"), std::string::npos);
  EXPECT_NE(text.find("rcmsim_arm_collision"), std::string::npos);  // collision geometry, apart
  // from another folder, by MuJoCo's own file loader: the meshes are found by absolute path
  std::filesystem::create_directories(tmp / "elsewhere");
  std::filesystem::copy_file(xml, tmp / "elsewhere/copy.xml");
  std::string warning;
  const sim::MjModelPtr m = sim::loadModelFromFile(tmp / "elsewhere/copy.xml", &warning);
  ASSERT_TRUE(m);
  EXPECT_GE(m->nmesh, 2);
  EXPECT_EQ(m->nu, 6);
  // a bad --out folder, and no --out
  EXPECT_EQ(rcmsim("export-mjcf '" + yaml + "' --out /nonexistent/dir/w.xml", tmp).status, 2);
  EXPECT_EQ(rcmsim("export-mjcf '" + yaml + "'", tmp).status, 1);
}

}  // namespace
}  // namespace rcmsim::testing
