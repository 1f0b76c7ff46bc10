#include "rcmsim/scenario/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include "rcmsim/description/urdf_loader.hpp"
#include "rcmsim/scenario/arm_check.hpp"
#include "rcmsim/scenario/path_points.hpp"

namespace rcmsim::scenario {
namespace {

const std::string kBadDir = std::string(RCMSIM_TEST_DIR) + "/scenario/bad/";
const std::string kScenarioDir = RCMSIM_SCENARIO_DIR;

control::ArmModel urdfArm() {
  return description::loadArmModelFromUrdf(std::string(RCMSIM_MODEL_DIR) + "/arm.urdf");
}

// a minimal valid scenario body
const char* kMinimal = "path:\n  points: [[0, 0, 0], [0, 0, -0.01], [0.002, 0, -0.02]]\n";

double polylineLength(const std::vector<Eigen::Vector3d>& p) {
  double length = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) length += (p[i] - p[i - 1]).norm();
  return length;
}

// ---- shipped scenarios ---------------------------------------------------------------------

TEST(ShippedScenarios, EveryFileLoadsAndFitsTheArm) {
  const control::ArmModel arm = urdfArm();
  std::set<std::string> names;
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kScenarioDir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    Scenario s;
    ASSERT_NO_THROW(s = loadScenario(entry.path().string()));
    if (s.robot.urdf.empty()) {
      EXPECT_NO_THROW(validateAgainstArm(s, arm));
    } else {
      // another shipped arm: its lists fit its own URDF (the start is found at run time)
      control::ArmModel other;
      ASSERT_NO_THROW(other = description::loadArmModelFromUrdf(s.robot.urdf_resolved));
      EXPECT_NO_THROW(validateJointLists(s, other.dof, s.robot.urdf_resolved));
      if (!s.robot.initial_q_auto) {
        EXPECT_NO_THROW(validateAgainstArm(s, other));
      }
    }
    EXPECT_TRUE(names.insert(s.name).second) << "duplicate name " << s.name;
    // every shipped scenario states the thresholds every run is measured against: an RCM
    // bound, the whole path, and commands within the arm's limits
    EXPECT_TRUE(s.expect.rcm_error_max.has_value());
    ASSERT_TRUE(s.expect.path_progress_min.has_value());
    EXPECT_EQ(*s.expect.path_progress_min, 1.0);
    ASSERT_TRUE(s.expect.admissible.has_value());
    EXPECT_TRUE(*s.expect.admissible);
    const std::vector<Eigen::Vector3d> p_R = pathPointsTrocar(s);
    EXPECT_GE(polylineLength(p_R), 0.040);
    // paths enter straight along -z first
    const Eigen::Vector3d first = (p_R[1] - p_R[0]).normalized();
    EXPECT_NEAR(first.z(), -1.0, 1e-12);
    ++count;
  }
  EXPECT_GE(count, 8);
  for (const char* required : {"default", "paper_replication", "tilted_normal", "long_tool",
                               "stiff_trocar", "soft_trocar", "helix-dynamic", "csv_path"}) {
    EXPECT_TRUE(names.count(required)) << required;
  }
}

TEST(ShippedScenarios, PaperReplicationHasThePapersSettings) {
  const Scenario s = loadScenario(kScenarioDir + "/paper_replication.yaml");
  EXPECT_EQ(s.mode, Mode::kKinematic);
  EXPECT_EQ(s.kinematic.integration, KinematicIntegration::kPose);
  EXPECT_DOUBLE_EQ(s.control.period, 0.1);
  EXPECT_DOUBLE_EQ(s.control.lambda, 10.0);
  EXPECT_DOUBLE_EQ(s.control.approach_gain, 0.3);
  EXPECT_DOUBLE_EQ(s.control.beta, -10.0);
  EXPECT_DOUBLE_EQ(s.control.v_tissue, 0.003);
  EXPECT_DOUBLE_EQ(s.control.approach_tolerance, 1e-4);
  ASSERT_TRUE(s.expect.path_error_std && s.expect.rcm_error_max);
  // the shipped bands are no looser than the paper's targets
  EXPECT_LE(*s.expect.path_error_std, 2.6e-5);
  EXPECT_LE(*s.expect.rcm_error_max, 1e-6);
  const std::vector<Eigen::Vector3d> p_R = pathPointsTrocar(s);
  const double length = polylineLength(p_R);
  EXPECT_GE(length, 0.040);
  EXPECT_LE(length, 0.070);
  // inside a sphere below the incision point: radius 30 mm about (0, 0, -30 mm)
  for (const Eigen::Vector3d& p : p_R) {
    EXPECT_LE((p - Eigen::Vector3d(0, 0, -0.030)).norm(), 0.030 + 1e-12);
  }
}

TEST(ShippedScenarios, DefaultIsDynamicAtOneKilohertz) {
  const Scenario s = loadScenario(kScenarioDir + "/default.yaml");
  EXPECT_EQ(s.mode, Mode::kDynamic);
  EXPECT_DOUBLE_EQ(s.control.period, 0.001);
  EXPECT_DOUBLE_EQ(s.physics.timestep, 0.001);
  ASSERT_TRUE(s.expect.rcm_error_max && s.expect.path_error_rms);
  // the shipped bands are no looser than the targets (RCM 50 um, path RMS 26 um)
  EXPECT_LE(*s.expect.rcm_error_max, 5e-5);
  EXPECT_LE(*s.expect.path_error_rms, 2.6e-5);
  EXPECT_EQ(s.path.type, PathType::kPolyline);
  // 3D: the path leaves the z axis in both x and y
  double max_x = 0.0, max_y = 0.0;
  for (const Eigen::Vector3d& p : pathPointsTrocar(s)) {
    max_x = std::max(max_x, std::abs(p.x()));
    max_y = std::max(max_y, std::abs(p.y()));
  }
  EXPECT_GT(max_x, 1e-3);
  EXPECT_GT(max_y, 1e-3);
}

TEST(ShippedScenarios, TiltedNormalIsThirtyDegrees) {
  const Scenario s = loadScenario(kScenarioDir + "/tilted_normal.yaml");
  EXPECT_NEAR(std::acos(s.trocar.normal.dot(Eigen::Vector3d::UnitZ())), 30.0 * M_PI / 180.0, 1e-9);
  EXPECT_NEAR(s.trocar.normal.norm(), 1.0, 1e-15);
}

TEST(ShippedScenarios, LongToolInsertsDeep) {
  const Scenario s = loadScenario(kScenarioDir + "/long_tool.yaml");
  EXPECT_DOUBLE_EQ(s.tool.length, 0.30);
  double depth = 0.0;
  for (const Eigen::Vector3d& p : pathPointsTrocar(s)) depth = std::max(depth, -p.z());
  EXPECT_NEAR(depth, 0.060, 1e-12);
}

TEST(ShippedScenarios, CsvPathReadsItsFile) {
  const Scenario s = loadScenario(kScenarioDir + "/csv_path.yaml");
  EXPECT_EQ(s.path.type, PathType::kCsv);
  ASSERT_EQ(s.path.points.size(), 9u);
  EXPECT_TRUE(s.path.points[2].isApprox(Eigen::Vector3d(0.002, -0.002, -0.010)));
}

TEST(ShippedScenarios, StiffAndSoftTrocarsDiffer) {
  const Scenario stiff = loadScenario(kScenarioDir + "/stiff_trocar.yaml");
  const Scenario soft = loadScenario(kScenarioDir + "/soft_trocar.yaml");
  EXPECT_GT(stiff.trocar.stiffness, 4.0 * soft.trocar.stiffness);
  EXPECT_DOUBLE_EQ(stiff.trocar.normalStiffness(), 2000.0);
  EXPECT_DOUBLE_EQ(soft.trocar.normalStiffness(), 100.0);
}

// ---- defaults --------------------------------------------------------------------------------

TEST(ScenarioLoader, MinimalFileGetsTheDocumentedDefaults) {
  const Scenario s = loadScenarioFromString(kMinimal, "minimal.yaml");
  EXPECT_EQ(s.mode, Mode::kDynamic);
  EXPECT_DOUBLE_EQ(s.duration, 60.0);
  EXPECT_DOUBLE_EQ(s.control.period, 0.001);
  EXPECT_DOUBLE_EQ(s.control.lambda, 10.0);
  EXPECT_DOUBLE_EQ(s.control.beta, -10.0);
  EXPECT_DOUBLE_EQ(s.trocar.stiffness, 500.0);
  EXPECT_DOUBLE_EQ(s.trocar.normalStiffness(), 500.0);
  EXPECT_DOUBLE_EQ(s.trocar.normalDamping(), 5.0);
  EXPECT_DOUBLE_EQ(s.trocar.clearance, 5e-4);
  EXPECT_DOUBLE_EQ(s.watchdog.rcm_error_limit, 2e-3);
  EXPECT_DOUBLE_EQ(s.watchdog.trocar_force_limit, 5.0);
  EXPECT_EQ(s.output.width, 640);
  EXPECT_EQ(s.output.height, 480);
  EXPECT_EQ(s.output.fps, 30);
  EXPECT_EQ(s.output.camera, CameraView::kOverview);
  EXPECT_FALSE(s.output.video);
  EXPECT_TRUE(s.output.plots);
  EXPECT_EQ(s.output.log_every, 1);
  EXPECT_EQ(s.control.null_space, NullspaceMethod::Analytic);
  EXPECT_EQ(s.physics.integrator, PhysicsIntegrator::kImplicitFast);
  EXPECT_FALSE(s.expect.rcm_error_max.has_value());
  const double q_default[7] = {0, -0.3, 0, -2.2, 0, 2.0, 0.8};
  for (int i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(s.robot.initial_q[i], q_default[i]);
  // command limits: enforced, with Franka's published Panda acceleration and jerk limits
  EXPECT_EQ(s.control.limit_mode, LimitsMode::Enforce);
  const double acc[7] = {15, 7.5, 10, 12.5, 15, 20, 20};
  const double jerk[7] = {7500, 3750, 5000, 6250, 7500, 10000, 10000};
  for (int i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(s.robot.acceleration_limits[i], acc[i]);
    EXPECT_DOUBLE_EQ(s.robot.jerk_limits[i], jerk[i]);
  }
  EXPECT_DOUBLE_EQ(s.control.max_tip_speed, 0.02);
  EXPECT_DOUBLE_EQ(s.control.max_tool_angular_speed, 0.3);
  EXPECT_DOUBLE_EQ(s.control.corner_tolerance, 2e-6);
  EXPECT_DOUBLE_EQ(s.path.corner_radius, 0.0);
  EXPECT_FALSE(s.expect.admissible.has_value());
}

TEST(ScenarioLoader, ReadsEveryOptionalKey) {
  const std::string yaml = R"(
name: all-keys
mode: kinematic
kinematic: {integration: joint}
control: {nullspace: svd, damping: 0.01, joint_limit_gain: 0.5, limits: report,
          max_tip_speed: 0.05, max_tool_angular_speed: 0.5, corner_tolerance: 1e-5}
robot:
  limits: {acceleration: [1, 2, 3, 4, 5, 6, 7], jerk: [10, 20, 30, 40, 50, 60, 70]}
physics: {integrator: implicit}
trocar: {clearance: 0.001, normal_stiffness: 800, normal_damping: 2}
watchdog: {rcm_error_limit: 0.003, trocar_force_limit: 7}
output:
  video: true
  side_by_side: true
  camera: free
  free_camera: {lookat: [0.5, 0.1, 0.2], distance: 0.6, azimuth: 90, elevation: -30}
  log_every: 10
expect: {rcm_error_rms: 1e-5, path_error_max: 2e-4, trocar_force_max: 1.5, path_progress_min: 0.99,
         admissible: true, rcm_drift_slope_max: -1e-7, rcm_drift_ratio_max: 1.5}
path: {type: circle, entry_depth: 0.004, radius: 0.003, turns: 1, points_per_turn: 16}
)";
  const Scenario s = loadScenarioFromString(yaml, "all.yaml");
  EXPECT_EQ(s.name, "all-keys");
  EXPECT_EQ(s.kinematic.integration, KinematicIntegration::kJoint);
  EXPECT_EQ(s.control.null_space, NullspaceMethod::Svd);
  EXPECT_EQ(s.physics.integrator, PhysicsIntegrator::kImplicit);
  EXPECT_DOUBLE_EQ(s.control.dls_max_damping, 0.01);
  EXPECT_DOUBLE_EQ(s.trocar.normalStiffness(), 800.0);
  EXPECT_DOUBLE_EQ(s.trocar.normalDamping(), 2.0);
  EXPECT_DOUBLE_EQ(s.watchdog.trocar_force_limit, 7.0);
  EXPECT_TRUE(s.output.video);
  EXPECT_TRUE(s.output.side_by_side);
  EXPECT_EQ(s.output.camera, CameraView::kFree);
  EXPECT_DOUBLE_EQ(s.output.free_camera.elevation, -30.0);
  EXPECT_EQ(s.output.log_every, 10);
  ASSERT_TRUE(s.expect.path_progress_min);
  EXPECT_DOUBLE_EQ(*s.expect.path_progress_min, 0.99);
  EXPECT_EQ(s.path.type, PathType::kCircle);
  EXPECT_EQ(s.path.helix.points_per_turn, 16);
  EXPECT_EQ(s.control.limit_mode, LimitsMode::Report);
  EXPECT_DOUBLE_EQ(s.control.max_tip_speed, 0.05);
  EXPECT_DOUBLE_EQ(s.control.max_tool_angular_speed, 0.5);
  EXPECT_DOUBLE_EQ(s.control.corner_tolerance, 1e-5);
  EXPECT_DOUBLE_EQ(s.robot.acceleration_limits[6], 7.0);
  EXPECT_DOUBLE_EQ(s.robot.jerk_limits[1], 20.0);
  ASSERT_TRUE(s.expect.admissible);
  EXPECT_TRUE(*s.expect.admissible);
  ASSERT_TRUE(s.expect.rcm_drift_slope_max);
  EXPECT_DOUBLE_EQ(*s.expect.rcm_drift_slope_max, -1e-7);  // a slope bound may be negative
  ASSERT_TRUE(s.expect.rcm_drift_ratio_max);
  EXPECT_DOUBLE_EQ(*s.expect.rcm_drift_ratio_max, 1.5);
}

// ---- malformed fixtures: one line naming the file and the key path ---------------------------

struct BadCase {
  const char* file;     // in tests/scenario/bad/
  const char* key;      // expected ScenarioError::key()
  const char* excerpt;  // expected part of the message
  bool arm_check;       // the error comes from validateAgainstArm()
};

class BadScenarioFixture : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenarioFixture, NamesFileAndKeyInOneLine) {
  const BadCase& c = GetParam();
  const std::string path = kBadDir + c.file;
  try {
    const Scenario s = loadScenario(path);
    if (c.arm_check) validateAgainstArm(s, urdfArm());
    FAIL() << "no error for " << c.file;
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), c.key) << what;
    const std::string prefix =
        path + ": " + (std::string(c.key).empty() ? "" : std::string(c.key) + ": ");
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
    EXPECT_NE(what.find(c.excerpt), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, BadScenarioFixture,
    ::testing::Values(
        BadCase{"unknown_key.yaml", "colour", "unknown key", false},
        BadCase{"typo_lambda.yaml", "control.lamda", "unknown key (did you mean 'lambda'?)", false},
        BadCase{"wrong_type.yaml", "trocar.stiffness", "expected a number (N/m), got a sequence",
                false},
        BadCase{"quoted_number.yaml", "trocar.damping", "got the string '5'", false},
        BadCase{"negative_stiffness.yaml", "trocar.stiffness", "-3 must be > 0 N/m", false},
        BadCase{"empty_path.yaml", "path.points", "0 point(s), expected at least 2", false},
        BadCase{"repeated_points.yaml", "path.points[2]", "zero-length segment", false},
        BadCase{"nan_value.yaml", "control.beta", "'.nan' must be a finite number", false},
        BadCase{"inf_value.yaml", "trocar.position[1]", "'-.inf' must be a finite number", false},
        BadCase{"joint_out_of_limits.yaml", "robot.initial_q[3]",
                "0.5 rad is outside the limits [-3.0718, -0.0698] rad of joint 'joint4'", true},
        BadCase{"wrong_joint_count.yaml", "robot.initial_q",
                "6 values, expected one per joint: the arm of the URDF has 7", true},
        BadCase{"unknown_mode.yaml", "mode",
                "'dynamc' is not one of kinematic, dynamic (did you mean 'dynamic'?)", false},
        BadCase{"unknown_integrator.yaml", "physics.integrator",
                "'implicitfst' is not one of implicitfast, implicit (did you mean 'implicitfast'?)",
                false},
        BadCase{"does_not_exist.yaml", "", "cannot read the scenario file: it does not exist", false},
        BadCase{"point_outside.yaml", "path.points[2]", "outside the body", false},
        BadCase{"unreachable_trocar.yaml", "trocar.position", "beyond the reach bound", true},
        BadCase{"syntax_error.yaml", "", "line 4", false},
        BadCase{"not_at_incision.yaml", "path.points[0]", "paths begin at the incision point",
                false},
        BadCase{"nested_unknown.yaml", "output.free_camera.zoom", "unknown key", false},
        BadCase{"bad_name.yaml", "name", "'my run/1' must be a file-name token", false},
        BadCase{"duplicate_key.yaml", "control.beta", "duplicate key", false},
        BadCase{"unstable_gain.yaml", "control.lambda", "must be <= 2", false},
        BadCase{"foreign_path_key.yaml", "path.radius", "is not a key of path.type 'polyline'",
                false},
        BadCase{"missing_path.yaml", "path", "missing", false},
        BadCase{"csv_bad_row.yaml", "path.file", "bad_row.csv:4: 2 column(s), expected 3", false},
        BadCase{"misplaced_key.yaml", "stiffness", "did you mean 'trocar.stiffness'?", false},
        BadCase{"jerk_count.yaml", "robot.limits.jerk",
                "6 values, expected one per joint: the arm of the URDF has 7", true},
        BadCase{"negative_acceleration.yaml", "robot.limits.acceleration[1]",
                "-7.5 must be > 0 rad/s^2", false},
        BadCase{"unknown_limits_mode.yaml", "control.limits",
                "'enforced' is not one of enforce, report", false},
        BadCase{"zero_tip_speed.yaml", "control.max_tip_speed", "0 must be > 0 m/s", false},
        BadCase{"large_timestep.yaml", "physics.timestep", "0.05 must be <= 0.01 s", false}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string n = info.param.file;
      n = n.substr(0, n.find('.'));
      return n;
    });

TEST(ScenarioLoader, SyntaxErrorReportsTheLine) {
  try {
    loadScenario(kBadDir + "syntax_error.yaml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.line(), 4) << e.what();
    EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos);
  }
}

TEST(ScenarioLoader, ValueErrorsCarryTheLineOfTheValue) {
  try {
    loadScenario(kBadDir + "negative_stiffness.yaml");
    FAIL();
  } catch (const ScenarioError& e) {
    // a range error is found after reading, so no line; a type error knows its line
    EXPECT_EQ(e.line(), 0);
  }
  try {
    loadScenario(kBadDir + "wrong_type.yaml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.line(), 3) << e.what();
  }
}

TEST(ScenarioLoader, EmptyDocumentAndNonMapRoot) {
  EXPECT_THROW(loadScenarioFromString("", "empty.yaml"), ScenarioError);
  EXPECT_THROW(loadScenarioFromString("- 1\n- 2\n", "list.yaml"), ScenarioError);
}

TEST(ScenarioLoader, RejectsNonFiniteInEveryNumberForm) {
  for (const char* v : {".nan", ".NaN", ".inf", "-.inf", "+.inf", "nan", "inf", "1e999"}) {
    SCOPED_TRACE(v);
    const std::string yaml = std::string("duration: ") + v + "\n" + kMinimal;
    try {
      loadScenarioFromString(yaml, "x.yaml");
      FAIL();
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.key(), "duration") << e.what();
    }
  }
}

TEST(ScenarioLoader, IntegersAndBooleansAreStrict) {
  const auto keyOf = [](const std::string& yaml) {
    try {
      loadScenarioFromString(yaml + kMinimal, "x.yaml");
    } catch (const ScenarioError& e) {
      return e.key();
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(keyOf("output: {width: 640.5}\n"), "output.width");
  EXPECT_EQ(keyOf("output: {width: 641}\n"), "output.width");  // odd: not yuv420p-encodable
  EXPECT_EQ(keyOf("output: {log_every: 0}\n"), "output.log_every");
  EXPECT_EQ(keyOf("output: {video: maybe}\n"), "output.video");
  EXPECT_EQ(keyOf("output: {video: 1}\n"), "output.video");
  EXPECT_EQ(keyOf("output: {camera: top}\n"), "output.camera");
  EXPECT_EQ(keyOf("output: {video: true}\n"), "(no error)");
}

// ---- overrides ---------------------------------------------------------------------------

TEST(ScenarioOverrides, AreAppliedBeforeValidation) {
  const Scenario s =
      loadScenario(kScenarioDir + "/default.yaml", {{"control.beta", "-2"},
                                                    {"trocar.stiffness", "300"},
                                                    {"robot.initial_q[3]", "-2.0"},
                                                    {"trocar.normal", "[0, 1, 1]"},
                                                    {"output.video", "true"},
                                                    {"expect.path_error_max", "1e-3"}});
  EXPECT_DOUBLE_EQ(s.control.beta, -2.0);
  EXPECT_DOUBLE_EQ(s.trocar.stiffness, 300.0);
  EXPECT_DOUBLE_EQ(s.robot.initial_q[3], -2.0);
  EXPECT_DOUBLE_EQ(s.robot.initial_q[2], 0.0);  // its neighbours stay
  EXPECT_NEAR(s.trocar.normal.y(), std::sqrt(0.5), 1e-15);
  EXPECT_TRUE(s.output.video);
  ASSERT_TRUE(s.expect.path_error_max);
  EXPECT_DOUBLE_EQ(*s.expect.path_error_max, 1e-3);
  EXPECT_EQ(s.overrides.size(), 6u);
}

TEST(ScenarioOverrides, CreateMissingSections) {
  const Scenario s =
      loadScenarioFromString(kMinimal, "min.yaml", {{"watchdog.trocar_force_limit", "9"}});
  EXPECT_DOUBLE_EQ(s.watchdog.trocar_force_limit, 9.0);
}

TEST(ScenarioOverrides, SetOneElementOfAListLeftAtItsDefault) {
  // kMinimal has no robot section: the element is set on the default list, the rest kept
  const Scenario s = loadScenarioFromString(
      kMinimal, "min.yaml", {{"robot.initial_q[3]", "-2.0"}, {"robot.limits.jerk[1]", "3000"}});
  const Scenario d;
  for (int i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(s.robot.initial_q[i], i == 3 ? -2.0 : d.robot.initial_q[i]) << i;
    EXPECT_DOUBLE_EQ(s.robot.jerk_limits[i], i == 1 ? 3000.0 : d.robot.jerk_limits[i]) << i;
  }
  // an index past the list is still refused, naming it
  EXPECT_THROW(loadScenarioFromString(kMinimal, "min.yaml", {{"robot.initial_q[9]", "0"}}),
               ScenarioError);
}

TEST(ScenarioOverrides, AreTypeAndRangeCheckedLikeFileValues) {
  const auto errorOf = [](const ParamOverride& o) -> std::string {
    try {
      loadScenario(kScenarioDir + "/default.yaml", {o});
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.file(), kScenarioDir + "/default.yaml");
      return e.key() + " | " + e.what();
    }
    return "(no error)";
  };
  const std::string type = errorOf({"control.beta", "abc"});
  EXPECT_EQ(type.rfind("control.beta | ", 0), 0u) << type;
  EXPECT_NE(type.find("expected a number (1/s), got 'abc' (set by --param)"), std::string::npos)
      << type;

  const std::string range = errorOf({"trocar.stiffness", "-3"});
  EXPECT_NE(range.find("trocar.stiffness: -3 must be > 0 N/m (set by --param)"), std::string::npos)
      << range;

  const std::string sign = errorOf({"control.beta", "5"});
  EXPECT_NE(sign.find("control.beta: 5 must be < 0 1/s"), std::string::npos) << sign;

  const std::string typo = errorOf({"control.lamda", "3"});
  EXPECT_NE(typo.find("control.lamda: unknown key (did you mean 'lambda'?)"), std::string::npos)
      << typo;

  const std::string index = errorOf({"robot.initial_q[7]", "0"});
  EXPECT_EQ(index.rfind("robot.initial_q[7] | ", 0), 0u) << index;

  // an index too large for any number type: one line naming the key, not the C++ library's
  // text ("stoul")
  try {
    loadScenario(kScenarioDir + "/default.yaml", {{"robot.initial_q[99999999999999999999]", "0"}});
    ADD_FAILURE() << "accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--param: robot.initial_q[99999999999999999999]: malformed key path: index "
              "[99999999999999999999] is out of range (at most 1000000)");
  }

  const std::string nan = errorOf({"tool.length", ".nan"});
  EXPECT_EQ(nan.rfind("tool.length | ", 0), 0u) << nan;

  EXPECT_EQ(errorOf({"control.lambda", "7"}), "(no error)");
}

// patient: the trocar on the abdomen (docs/patient.md)
TEST(PatientPort, TheTrocarSitsOnTheAbdomenAtThePortWithItsNormal) {
  const std::string yaml =
      "patient:\n  enabled: true\n  pose: {xyz: [0.5, 0.05, 0.1], rpy: [0, 0, 0.3]}\n"
      "  abdomen: {size: [0.15, 0.2, 0.1]}\n  port: [0.03, -0.06]\n"
      "path:\n  points: [[0, 0, 0], [0, 0, -0.01]]\n";
  const Scenario s = loadScenarioFromString(yaml, "p.yaml");
  const control::PatientGeometry g = patientGeometry(s);
  // on the surface: (x/a)^2 + (y/b)^2 + (z/c)^2 = 1 in P, and the normal is the gradient there
  const Eigen::Vector3d p = g.X_WP.inverse() * s.trocar.position;
  EXPECT_NEAR(p.x(), 0.03, 1e-12);
  EXPECT_NEAR(p.y(), -0.06, 1e-12);
  EXPECT_NEAR(p.cwiseQuotient(g.abdomen_semi_axes).squaredNorm(), 1.0, 1e-12);
  const Eigen::Vector3d n_P = g.X_WP.linear().transpose() * s.trocar.normal;
  const Eigen::Vector3d grad = p.cwiseQuotient(g.abdomen_semi_axes.cwiseProduct(g.abdomen_semi_axes)).normalized();
  EXPECT_LT((n_P - grad).norm(), 1e-12);
  // a normal the file gives is kept; the derived point written back reads back
  const Scenario tilted = loadScenarioFromString(yaml + "trocar:\n  normal: [0, -0.6, 0.8]\n", "p.yaml");
  EXPECT_LT((tilted.trocar.normal - Eigen::Vector3d(0, -0.6, 0.8)).norm(), 1e-12);
  EXPECT_EQ(tilted.trocar.position, s.trocar.position);
  // another point contradicts the port, named; a port off the footprint is refused
  try {
    loadScenarioFromString(yaml + "trocar:\n  position: [0.5, 0, 0.2]\n", "p.yaml");
    ADD_FAILURE() << "accepted a trocar.position off the port";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), "trocar.position");
  }
  try {
    loadScenarioFromString(yaml, "p.yaml", {{"patient.port", "[0.2, 0]"}});
    ADD_FAILURE() << "accepted a port off the abdomen";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), "patient.port");
  }
}

}  // namespace
}  // namespace rcmsim::scenario
