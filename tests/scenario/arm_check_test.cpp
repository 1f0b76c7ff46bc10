#include "rcmsim/scenario/arm_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rcmsim/description/urdf_loader.hpp"
#include "rcmsim/scenario/scenario_error.hpp"

namespace rcmsim::scenario {
namespace {

control::ArmModel urdfArm() {
  return description::loadArmModelFromUrdf(std::string(RCMSIM_MODEL_DIR) + "/arm.urdf");
}

Scenario validScenario() {
  Scenario s;
  s.source = "code";
  s.path.points = {{0, 0, 0}, {0, 0, -0.01}};
  return s;
}

std::string keyOfError(const Scenario& s, const control::ArmModel& arm) {
  try {
    validateAgainstArm(s, arm);
  } catch (const ScenarioError& e) {
    return e.key();
  }
  return "(no error)";
}

TEST(ScenarioArmCheck, ReachBoundIsTheSumOfTheUrdfOffsets) {
  // models/arm.urdf, by hand: joint3 0.316, joint4 0.0825, joint5 |(-0.0825, 0.384)|, joint7
  // 0.088, flange 0.107 (joints 2 and 6 have no offset); the shoulder is joint1 at z = 0.333
  const double expected = 0.316 + 0.0825 + std::hypot(0.0825, 0.384) + 0.088 + 0.107 + 0.2;
  const control::ArmModel arm = urdfArm();
  EXPECT_NEAR(armReachBound(arm, 0.2), expected, 1e-12);
  EXPECT_TRUE(armShoulderWorld(arm).isApprox(Eigen::Vector3d(0, 0, 0.333), 1e-12));
}

TEST(ScenarioArmCheck, DefaultScenarioPasses) {
  EXPECT_EQ(keyOfError(validScenario(), urdfArm()), "(no error)");
}

TEST(ScenarioArmCheck, JointLimitsAreInclusiveAndNamed) {
  const control::ArmModel arm = urdfArm();
  Scenario s = validScenario();
  s.robot.initial_q[3] = -0.0698;  // exactly at the upper limit of joint 4
  EXPECT_EQ(keyOfError(s, arm), "(no error)");
  s.robot.initial_q[3] = -0.0697;
  EXPECT_EQ(keyOfError(s, arm), "robot.initial_q[3]");
  s = validScenario();
  s.robot.initial_q[5] = -0.02;  // joint 6 lower limit -0.0175
  EXPECT_EQ(keyOfError(s, arm), "robot.initial_q[5]");
}

TEST(ScenarioArmCheck, TrocarBeyondTheReachBoundIsRejected) {
  const control::ArmModel arm = urdfArm();
  const double reach = armReachBound(arm, 0.2);
  Scenario s = validScenario();
  // along +x from the shoulder, normal towards the robot so that the initial tip is outside
  s.trocar.normal = -Eigen::Vector3d::UnitX();
  s.trocar.position = Eigen::Vector3d(0, 0, 0.333) + (reach - 1e-3) * Eigen::Vector3d::UnitX();
  EXPECT_EQ(keyOfError(s, arm), "(no error)");
  s.trocar.position = Eigen::Vector3d(0, 0, 0.333) + (reach + 1e-3) * Eigen::Vector3d::UnitX();
  EXPECT_EQ(keyOfError(s, arm), "trocar.position");
  // a longer tool reaches farther
  s.tool.length = 0.2 + 2e-3;
  EXPECT_EQ(keyOfError(s, arm), "(no error)");
}

TEST(ScenarioArmCheck, InitialTipInsideTheBodyIsRejected) {
  const control::ArmModel arm = urdfArm();
  Scenario s = validScenario();
  // the default tip is at z = 0.3165 m: a tissue plane at z = 0.32 puts it 3.5 mm inside
  s.trocar.position.z() = 0.32;
  EXPECT_EQ(keyOfError(s, arm), "robot.initial_q");
  s.trocar.position.z() = 0.31;
  EXPECT_EQ(keyOfError(s, arm), "(no error)");
}

}  // namespace
}  // namespace rcmsim::scenario
