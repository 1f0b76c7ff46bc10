#include "rcmsim/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "rcmsim/scenario/scenario_error.hpp"

namespace rcmsim::scenario {
namespace {

Scenario validScenario() {
  Scenario s;
  s.source = "code";
  s.path.points = {{0, 0, 0}, {0, 0, -0.01}, {0.002, 0, -0.02}};
  return s;
}

std::string keyOfError(const Scenario& s) {
  try {
    s.validate();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "code");
    return e.key();
  }
  return "(no error)";
}

TEST(ScenarioValidate, DefaultsWithAPathAreValid) {
  EXPECT_EQ(keyOfError(validScenario()), "(no error)");
}

TEST(ScenarioValidate, DefaultScenarioWithoutPathIsInvalid) {
  Scenario s;
  s.source = "code";
  EXPECT_EQ(keyOfError(s), "path.points");
}

struct Mutation {
  const char* key;
  std::function<void(Scenario&)> apply;
};

TEST(ScenarioValidate, EachRangeCheckNamesItsKey) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Mutation> mutations = {
      {"name", [](Scenario& s) { s.name = "a b"; }},
      {"name", [](Scenario& s) { s.name = ".."; }},
      {"duration", [](Scenario& s) { s.duration = 0.0; }},
      {"control.period", [](Scenario& s) { s.control.period = -1e-3; }},
      {"control.period", [](Scenario& s) { s.control.period = 2.0; }},
      {"control.lambda", [nan](Scenario& s) { s.control.lambda = nan; }},
      {"control.lambda", [](Scenario& s) { s.control.lambda = 2001.0; }},  // 2001 * 1 ms > 2
      {"control.approach_gain", [](Scenario& s) { s.control.approach_gain = 0.0; }},
      {"control.beta", [](Scenario& s) { s.control.beta = 0.0; }},
      {"control.beta", [](Scenario& s) { s.control.beta = -2500.0; }},
      {"control.v_tissue", [](Scenario& s) { s.control.v_tissue = -0.003; }},
      {"control.approach_tolerance", [](Scenario& s) { s.control.approach_tolerance = 0.0; }},
      {"control.damping", [](Scenario& s) { s.control.dls_max_damping = -1e-3; }},
      {"control.joint_limit_gain", [](Scenario& s) { s.control.joint_limit_gain = -1.0; }},
      {"physics.timestep", [](Scenario& s) { s.physics.timestep = 0.0; }},
      {"physics.timestep", [](Scenario& s) { s.physics.timestep = 0.0003; }},  // 1 ms / 0.3 ms
      {"physics.timestep",
       [](Scenario& s) { s.physics.timestep = 0.002; }},  // coarser than control
      {"robot.initial_q[5]", [nan](Scenario& s) { s.robot.initial_q[5] = nan; }},
      {"tool.length", [](Scenario& s) { s.tool.length = 0.0; }},
      {"tool.radius", [](Scenario& s) { s.tool.radius = 0.5; }},
      {"trocar.position[2]", [nan](Scenario& s) { s.trocar.position.z() = nan; }},
      {"trocar.normal", [](Scenario& s) { s.trocar.normal.setZero(); }},
      {"trocar.stiffness", [](Scenario& s) { s.trocar.stiffness = -3.0; }},
      {"trocar.damping", [](Scenario& s) { s.trocar.damping = -0.1; }},
      {"trocar.clearance", [](Scenario& s) { s.trocar.clearance = -1e-4; }},
      {"trocar.normal_stiffness", [](Scenario& s) { s.trocar.normal_stiffness = 0.0; }},
      {"trocar.normal_damping", [](Scenario& s) { s.trocar.normal_damping = -1.0; }},
      {"watchdog.rcm_error_limit", [](Scenario& s) { s.watchdog.rcm_error_limit = 0.0; }},
      {"watchdog.trocar_force_limit", [](Scenario& s) { s.watchdog.trocar_force_limit = -5.0; }},
      {"output.width", [](Scenario& s) { s.output.width = 8; }},
      {"output.height", [](Scenario& s) { s.output.height = 481; }},
      {"output.fps", [](Scenario& s) { s.output.fps = 0; }},
      {"output.log_every", [](Scenario& s) { s.output.log_every = 0; }},
      {"output.free_camera.distance", [](Scenario& s) { s.output.free_camera.distance = 0.0; }},
      {"output.free_camera.elevation", [](Scenario& s) { s.output.free_camera.elevation = 95.0; }},
      {"expect.rcm_error_max", [](Scenario& s) { s.expect.rcm_error_max = -1e-5; }},
      {"expect.path_progress_min", [](Scenario& s) { s.expect.path_progress_min = 1.5; }},
      {"path.radius",
       [](Scenario& s) {
         s.path.type = PathType::kHelix;
         s.path.helix.radius = 0.0;
       }},
      {"path.pitch",
       [](Scenario& s) {
         s.path.type = PathType::kHelix;
         s.path.helix.pitch = -0.001;
       }},
      {"path.points_per_turn",
       [](Scenario& s) {
         s.path.type = PathType::kCircle;
         s.path.helix.points_per_turn = 2;
       }},
      {"path.frame",
       [](Scenario& s) {
         s.path.type = PathType::kHelix;
         s.path.frame = PathFrame::kWorld;
       }},
  };
  for (const Mutation& m : mutations) {
    Scenario s = validScenario();
    m.apply(s);
    EXPECT_EQ(keyOfError(s), m.key);
  }
}

TEST(ScenarioValidate, PhysicsStepIsOnlyCheckedInDynamicMode) {
  Scenario s = validScenario();
  s.physics.timestep = 0.0003;
  s.mode = Mode::kKinematic;
  EXPECT_EQ(keyOfError(s), "(no error)");
  s.mode = Mode::kDynamic;
  s.control.period = 0.003;  // 10 steps of 0.3 ms
  EXPECT_EQ(keyOfError(s), "(no error)");
}

TEST(ScenarioValidate, DeadBeatGainsAtTheirLimitAreAccepted) {
  Scenario s = validScenario();
  s.mode = Mode::kKinematic;
  s.control.period = 0.1;
  s.control.lambda = 20.0;  // lambda * period = 2: the stability limit itself
  s.control.beta = -10.0;
  EXPECT_EQ(keyOfError(s), "(no error)");
}

TEST(ScenarioValidate, MessageHasTheDocumentedForm) {
  Scenario s = validScenario();
  s.trocar.stiffness = -3.0;
  try {
    s.validate();
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "code: trocar.stiffness: -3 must be > 0 N/m");
  }
}

TEST(ScenarioEnums, SpellLikeTheYaml) {
  EXPECT_STREQ(toString(Mode::kKinematic), "kinematic");
  EXPECT_STREQ(toString(Mode::kDynamic), "dynamic");
  EXPECT_STREQ(toString(KinematicIntegration::kJoint), "joint");
  EXPECT_STREQ(toString(NullspaceMethod::Svd), "svd");
  EXPECT_STREQ(toString(PathFrame::kWorld), "world");
  EXPECT_STREQ(toString(PathType::kHelix), "helix");
  EXPECT_STREQ(toString(PathType::kCsv), "csv");
  EXPECT_STREQ(toString(CameraView::kIncision), "incision");
}

TEST(ScenarioToolModel, CarriesLengthAndRadius) {
  Scenario s = validScenario();
  s.tool.length = 0.3;
  s.tool.radius = 0.004;
  const control::ToolModel t = s.toolModel();
  EXPECT_DOUBLE_EQ(t.length, 0.3);
  EXPECT_DOUBLE_EQ(t.radius, 0.004);
  EXPECT_TRUE(t.p_FT().isApprox(Eigen::Vector3d(0, 0, 0.3)));
}

}  // namespace
}  // namespace rcmsim::scenario

namespace rcmsim::scenario {
namespace {

// docs/robots.md: robot.base_pose and tool.mount take rpy as URDF does, R = Rz(yaw) Ry(pitch)
// Rx(roll), fixed axes; written out here with explicit matrices, not with the same Eigen call
TEST(PoseConfig, RpyIsRollPitchYawAboutFixedAxesAsInUrdf) {
  PoseConfig p;
  p.xyz = Eigen::Vector3d(0.1, -0.2, 0.3);
  p.rpy = Eigen::Vector3d(0.3, 0.2, 0.1);
  const double r = 0.3, pi = 0.2, y = 0.1;
  Eigen::Matrix3d Rx, Ry, Rz;
  Rx << 1, 0, 0, 0, std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r);
  Ry << std::cos(pi), 0, std::sin(pi), 0, 1, 0, -std::sin(pi), 0, std::cos(pi);
  Rz << std::cos(y), -std::sin(y), 0, std::sin(y), std::cos(y), 0, 0, 0, 1;
  const Eigen::Isometry3d X = p.isometry();
  EXPECT_LT((X.linear() - Rz * Ry * Rx).norm(), 1e-15);
  EXPECT_GT((X.linear() - Rx * Ry * Rz).norm(), 1e-3);  // the other order is another rotation
  EXPECT_EQ(X.translation(), p.xyz);
}

}  // namespace
}  // namespace rcmsim::scenario
