// What docs/robots.md says reaches the compiled world, read back from MuJoCo's model of a
// scenario: derived limits, the URDF's effort as the servo's force range, the armature, the
// scenario's joint friction added to the URDF's, servo gains, reserved names, and the run's
// world without collision geometry while export-mjcf's has it in group 3.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "rcmsim/description/robot_loader.hpp"
#include "rcmsim/run/model_paths.hpp"
#include "rcmsim/run/robot_setup.hpp"
#include "rcmsim/run/simulation_setup.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"
#include "rcmsim/sim/world_layout.hpp"
#include "rcmsim/sim/world_loader.hpp"

namespace rcmsim::run {
namespace {

std::string readText(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// a UR5e scenario (no limits in the file: derived), with joint friction
scenario::Scenario ur5e(const std::string& extra_robot = "") {
  return scenario::loadScenarioFromString("name: t\nrobot:\n  urdf: " + std::string(RCMSIM_MODEL_DIR) +
                                              "/ur5e.urdf\n" + extra_robot +
                                              "trocar:\n  position: [0.5, 0.1, 0.2]\n"
                                              "path:\n  points: [[0, 0, 0], [0, 0, -0.01]]\n",
                                          "t.yaml");
}

// the values of attribute `attr` of every <joint> of the URDF text, in file order
std::vector<double> urdfLimitAttr(const std::string& text, const std::string& attr) {
  std::vector<double> out;
  std::size_t at = 0;
  while ((at = text.find("<limit", at)) != std::string::npos) {
    const std::size_t end = text.find('>', at);
    const std::size_t a = text.find(attr + "=\"", at);
    if (a != std::string::npos && a < end) out.push_back(std::stod(text.substr(a + attr.size() + 2)));
    at = end;
  }
  return out;
}

TEST(RobotWorld, DerivedLimitsEffortArmatureFrictionAndGainsReachTheCompiledModel) {
  const scenario::Scenario s = ur5e("  joint_friction: 0.7\n");
  const RobotSetup r = setupRobot(s, RCMSIM_MODEL_DIR);
  const int n = r.arm.dof;
  ASSERT_EQ(n, 6);
  // the URDF's own numbers, read from its text (every UR5e joint is on the chain, in order)
  const std::string text = readText(RCMSIM_MODEL_DIR "/ur5e.urdf");
  const std::vector<double> velocity = urdfLimitAttr(text, "velocity");
  const std::vector<double> effort = urdfLimitAttr(text, "effort");
  ASSERT_EQ(velocity.size(), 6u);
  ASSERT_EQ(effort.size(), 6u);
  sim::MjModelPtr m = loadScenarioWorld(std::string(RCMSIM_MODEL_DIR) + "/world.xml.in", s, r);
  const sim::WorldLayout L = sim::resolveWorldLayout(m.get());
  // the gains at the initial q: MuJoCo's qM diagonal without the tool is M_ii (see the native
  // cross-check); here, kv against the generator's own inertia plus the armature
  const std::vector<double> M = description::jointInertiaDiagonal(r.description, r.initial_q);
  for (int i = 0; i < n; ++i) {
    SCOPED_TRACE("joint " + std::to_string(i));
    // derived limits: acceleration qd_max / 0.2 s, jerk that / 0.01 s
    EXPECT_DOUBLE_EQ(r.acceleration_limits[i], velocity[i] / 0.2);
    EXPECT_DOUBLE_EQ(r.jerk_limits[i], velocity[i] / 0.2 / 0.01);
    const int dof = L.arm_dof[i];
    const int act = i;  // act1..actN in joint order
    EXPECT_EQ(m->actuator_trnid[2 * act], m->dof_jntid[dof]);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * act + 1], velocity[i]);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * act], -velocity[i]);
    EXPECT_TRUE(m->actuator_forcelimited[act]);
    EXPECT_DOUBLE_EQ(m->actuator_forcerange[2 * act + 1], effort[i]);
    EXPECT_DOUBLE_EQ(m->dof_armature[dof], 0.1);
    EXPECT_DOUBLE_EQ(m->dof_frictionloss[dof], 0.7);  // the UR5e URDF gives none
    EXPECT_NEAR(m->actuator_gainprm[mjNGAIN * act], s.physics.servo_bandwidth * (M[i] + 0.1), 1e-9);
  }
  // no collision geometry of the arm in the run's world (group 3)
  for (int g = 0; g < m->ngeom; ++g) EXPECT_NE(m->geom_group[g], 3) << mj_id2name(m.get(), mjOBJ_GEOM, g);
}

// docs/robots.md quotes the Panda's servo gains at default.yaml's start
TEST(RobotWorld, ThePandasServoGainsAtTheDefaultStartAreTheDocumentedOnes) {
  const scenario::Scenario s = scenario::loadScenario(RCMSIM_SCENARIO_DIR "/default.yaml");
  const RobotSetup r = setupRobot(s, RCMSIM_MODEL_DIR);
  const double documented[7] = {1398, 3074, 1891, 1456, 220, 226, 200};  // N m s/rad
  ASSERT_EQ(r.mjcf.kv.size(), 7u);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(r.mjcf.kv[i], documented[i], 0.5) << "joint " << i + 1;
}

TEST(RobotWorld, ExportKeepsTheCollisionGeometryInGroupThree) {
  // awkward_meshes has <collision> elements
  const scenario::Scenario s = scenario::loadScenarioFromString(
      "name: t\nrobot:\n  urdf: " + std::string(RCMSIM_TEST_DIR) +
          "/description/urdf/awkward_meshes.urdf\n  base_pose: {xyz: [0, 0, 0.3], rpy: [0, 0, 0]}\n"
          "  initial_q: [0, 0.3, 1.0, 1.8415926535897931, 1.5707963267948966, 0]\n"
          "trocar:\n  position: [0.31477, 0, 0.2107]\npath:\n  points: [[0, 0, 0], [0, 0, -0.01]]\n",
      "t.yaml");
  RobotSetup r = setupRobot(s, RCMSIM_MODEL_DIR);
  const std::string tpl = std::string(RCMSIM_MODEL_DIR) + "/world.xml.in";
  sim::MjModelPtr run_model = loadScenarioWorld(tpl, s, r);
  int run_group3 = 0;
  for (int g = 0; g < run_model->ngeom; ++g) run_group3 += run_model->geom_group[g] == 3;
  useCollisionGeoms(r);
  sim::MjModelPtr export_model = loadScenarioWorld(tpl, s, r);
  int export_group3 = 0;
  for (int g = 0; g < export_model->ngeom; ++g) {
    if (export_model->geom_group[g] != 3) continue;
    ++export_group3;
    EXPECT_EQ(export_model->geom_contype[g], 0);  // never in a contact
    EXPECT_EQ(export_model->geom_conaffinity[g], 0);
  }
  EXPECT_EQ(run_group3, 0);
  EXPECT_GT(export_group3, 0);
}

// an edited awkward_order.urdf (tip tool0), read from its text
description::RobotDescription describe(const std::string& text, const std::string& name) {
  description::RobotSource src;
  src.urdf_path = name;
  src.tip_link = "tool0";
  return description::loadRobotDescriptionFromString(text, src);
}

// its MJCF with the servo gains at q = 0
description::ArmMjcf armAtZero(const description::RobotDescription& d) {
  description::ArmMjcfOptions o;
  o.q_servo = control::JointVector::Zero(d.dof());
  return description::generateArmMjcf(d, o);
}

TEST(RobotWorld, AUrdfNameTheWorldUsesItselfGetsThePrefix) {
  // awkward_order with its link3 named "tool" and joint4 named "trocar_x": the world's own names
  std::string text = readText(RCMSIM_TEST_DIR "/description/urdf/awkward_order.urdf");
  for (std::size_t at; (at = text.find("\"link3\"")) != std::string::npos;) text.replace(at, 7, "\"tool\"");
  for (std::size_t at; (at = text.find("\"joint4\"")) != std::string::npos;) text.replace(at, 8, "\"trocar_x\"");
  const description::RobotDescription d = describe(text, "renamed.urdf");
  const description::ArmMjcf mjcf = armAtZero(d);
  EXPECT_NE(mjcf.bodies.find("<body name=\"urdf_tool\""), std::string::npos);
  EXPECT_NE(mjcf.bodies.find("<joint name=\"urdf_trocar_x\""), std::string::npos);
  // one body named tool: the generator's own (holding the world's tool), not the URDF's link
  const std::size_t tool = mjcf.bodies.find("<body name=\"tool\" pos");
  ASSERT_NE(tool, std::string::npos);
  EXPECT_EQ(tool, mjcf.bodies.rfind("<body name=\"tool\" pos"));
  EXPECT_EQ(mjcf.joint_names[3], "urdf_trocar_x");
  // and the world compiles with it: no clash with its own tool and trocar
  sim::WorldConfig cfg;
  cfg.q_initial = control::JointVector::Zero(d.dof());
  for (int i = 0; i < d.dof(); ++i) {
    const control::RevoluteJoint& j = d.arm.joints[i];
    if (j.limited()) cfg.q_initial[i] = 0.5 * (j.q_min + j.q_max);
  }
  cfg.arm_assets = mjcf.assets;
  cfg.arm_bodies = mjcf.bodies;
  cfg.arm_actuators = mjcf.actuators;
  sim::MjModelPtr m = sim::loadWorld(std::string(RCMSIM_MODEL_DIR) + "/world.xml.in", cfg);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "urdf_tool"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_JOINT, "trocar_x"), 0);  // the world's own
}

// a non-physical tensor that is not diagonal in the link frame (rotated by its inertial rpy) is
// raised to the triangle's edge and written as principal axes that MuJoCo, which checks
// A + B >= C with no tolerance, compiles
TEST(RobotWorld, ARaisedRotatedTensorCompiles) {
  std::string text = readText(RCMSIM_TEST_DIR "/description/urdf/awkward_order.urdf");
  const std::string inertial =
      "<origin xyz=\"0 0 0.05\" rpy=\"0 0 0\"/>\n      <mass value=\"2.5\"/>\n      <inertia ixx=\"0.00308333\" "
      "ixy=\"0\" ixz=\"0\" iyy=\"0.00308333\" iyz=\"0\" izz=\"0.002\"/>";
  ASSERT_NE(text.find(inertial), std::string::npos);
  text.replace(text.find(inertial), inertial.size(),
               "<origin xyz=\"0 0 0.05\" rpy=\"0.3 0.2 0.1\"/><mass value=\"2.5\"/>"
               "<inertia ixx=\"0.7\" ixy=\"0.01\" ixz=\"0\" iyy=\"0.1\" iyz=\"0.02\" izz=\"0.1\"/>");
  const description::RobotDescription d = describe(text, "raised.urdf");
  const description::ArmMjcf mjcf = armAtZero(d);
  ASSERT_FALSE(mjcf.warnings.empty());
  EXPECT_NE(mjcf.warnings[0].find("is not physical"), std::string::npos) << mjcf.warnings[0];
  sim::WorldConfig cfg;
  cfg.q_initial = control::JointVector::Zero(d.dof());
  cfg.arm_assets = mjcf.assets;
  cfg.arm_bodies = mjcf.bodies;
  cfg.arm_actuators = mjcf.actuators;
  sim::MjModelPtr m = sim::loadWorld(std::string(RCMSIM_MODEL_DIR) + "/world.xml.in", cfg);
  const int b = mj_name2id(m.get(), mjOBJ_BODY, "link1");
  ASSERT_GE(b, 0);
  const double* I = m->body_inertia + 3 * b;
  std::printf("  link1 principal moments %.17g %.17g %.17g\n", I[0], I[1], I[2]);
  EXPECT_GE(I[0] + I[1], I[2]);
}

}  // namespace
}  // namespace rcmsim::run
