// toYaml(): the scenario as loaded, every default included, reads back to the same scenario.
#include "rcmsim/scenario/scenario_yaml.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "rcmsim/scenario/path_points.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"

namespace rcmsim::scenario {
namespace {

TEST(ScenarioYaml, EveryShippedScenarioRoundTripsToTheSameText) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(RCMSIM_SCENARIO_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const Scenario s = loadScenario(entry.path().string());
    const std::string text = toYaml(s);
    const Scenario back = loadScenarioFromString(text, entry.path().string());
    // the comment line naming the source aside, the second dump is the same text
    EXPECT_EQ(toYaml(back).substr(toYaml(back).find("\nname:")), text.substr(text.find("\nname:")));
    // and the path it describes is the same, point for point
    EXPECT_EQ(pathPointsWorld(back), pathPointsWorld(s));
    ++n;
  }
  EXPECT_EQ(n, 14);
}

TEST(ScenarioYaml, DefaultsAndOverridesAreWrittenOut) {
  const Scenario s = loadScenarioFromString(
      "name: t\npath:\n  points: [[0, 0, 0], [0, 0, -0.01]]\n", "t.yaml",
      {{"control.method", "augmented_jacobian"}, {"control.beta", "-4"}});
  const std::string y = toYaml(s);
  // a key the file never set, with its default
  EXPECT_NE(y.find("  trocar_filter: 0.025  # s\n"), std::string::npos) << y;
  EXPECT_NE(y.find("  stiffness: 500  # N/m\n"), std::string::npos);
  // the override, and the augmented gain it implies (k_task = -beta)
  EXPECT_NE(y.find("# --param control.beta=-4\n"), std::string::npos);
  EXPECT_NE(y.find("  method: augmented_jacobian\n"), std::string::npos);
  EXPECT_NE(y.find("    k_task: 4  # 1/s\n"), std::string::npos);
  // shortest round-trip numbers
  EXPECT_NE(y.find("  approach_tolerance: 1e-04  # m\n"), std::string::npos);
}

TEST(ScenarioYaml, AnotherArmsKeysRoundTrip) {
  // a study folder of its own, with the package folder it names (one that is not there is
  // refused)
  const std::string study = ::testing::TempDir() + "rcmsim_yaml_study";
  std::filesystem::create_directories(study + "/pkgs");
  const Scenario s = loadScenarioFromString(
      "name: t\nrobot:\n  urdf: arms/my.urdf\n  tip_link: tool0\n  package_path: [pkgs]\n"
      "  base_pose: {xyz: [0.1, 0, 0], rpy: [0, 0, 1.5]}\n"
      "tool:\n  mount: {xyz: [0, 0, 0.05], rpy: [0.5, 0, 0]}\n"
      "path:\n  points: [[0, 0, 0], [0, 0, -0.01]]\n",
      study + "/t.yaml");
  EXPECT_TRUE(s.robot.initial_q_auto);  // the default with robot.urdf set
  EXPECT_EQ(s.robot.acceleration_limits.size(), 0);  // derived from the URDF at run time
  const std::string y = toYaml(s);
  EXPECT_NE(y.find("  urdf: \"" + study + "/arms/my.urdf\"\n"), std::string::npos) << y;
  EXPECT_NE(y.find("  package_path: [\"" + study + "/pkgs\"]\n"), std::string::npos) << y;
  EXPECT_NE(y.find("  initial_q: auto"), std::string::npos) << y;
  const Scenario back = loadScenarioFromString(y, "/elsewhere/t.yaml");
  EXPECT_EQ(back.robot.urdf_resolved, study + "/arms/my.urdf");
  EXPECT_EQ(back.robot.tip_link, "tool0");
  EXPECT_EQ(back.robot.base_pose.rpy.z(), 1.5);
  EXPECT_EQ(back.tool.mount.xyz.z(), 0.05);
  EXPECT_EQ(back.tool.mount.rpy.x(), 0.5);
  EXPECT_TRUE(back.robot.initial_q_auto);
  EXPECT_EQ(toYaml(back).substr(toYaml(back).find("\nname:")), y.substr(y.find("\nname:")));
}

}  // namespace
}  // namespace rcmsim::scenario
