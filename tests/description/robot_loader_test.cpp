// loadRobotDescription() and generateArmMjcf() on the awkward but legal URDFs of
// tests/description/urdf/ and on the broken ones: what each must load to, or refuse with.
#include "rcmsim/description/robot_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>

#include "rcmsim/control/kinematics.hpp"
#include "rcmsim/description/arm_mjcf.hpp"

namespace rcmsim::description {
namespace {

const std::string kFixtures = std::string(RCMSIM_TEST_DIR) + "/description/urdf/";

RobotDescription load(const std::string& file, const std::string& tip = "",
                      std::vector<std::string> package_path = {}) {
  RobotSource src;
  src.urdf_path = kFixtures + file;
  src.tip_link = tip;
  src.package_path = std::move(package_path);
  return loadRobotDescription(src);
}

bool anyWarning(const std::vector<std::string>& warnings, const std::string& needle) {
  for (const auto& w : warnings) {
    if (w.find(needle) != std::string::npos) return true;
  }
  return false;
}

TEST(RobotLoader, LinksBeforeJointsAndRotatedOriginsGiveTheChainInJointOrder) {
  const RobotDescription d = load("awkward_order.urdf", "tool0");
  ASSERT_EQ(d.dof(), 7);
  EXPECT_EQ(d.base_link, "base");
  EXPECT_EQ(d.tip_link, "tool0");
  for (int i = 0; i < 7; ++i) EXPECT_EQ(d.arm.joints[i].name, "joint" + std::to_string(i + 1));
  // the default tip is the end of the chain, along the fixed tool0
  EXPECT_EQ(load("awkward_order.urdf").tip_link, "tool0");
}

TEST(RobotLoader, FixedLinksAfterTheTipAndForeignTagsAreMergedOrIgnored) {
  const RobotDescription d = load("awkward_extras.urdf", "flange");
  ASSERT_EQ(d.dof(), 7);
  // tcp and camera_link hang from the flange: merged into the last body
  const auto& merged = d.bodies.back().merged;
  EXPECT_NE(std::find(merged.begin(), merged.end(), "camera_link"), merged.end());
  EXPECT_NE(std::find(merged.begin(), merged.end(), "tcp"), merged.end());
  // without tip_link the single run of fixed children is followed to its end
  EXPECT_EQ(load("awkward_extras.urdf").tip_link, "camera_link");
}

TEST(RobotLoader, ContinuousJointsZeroAndMissingMassAndFullInertias) {
  const RobotDescription d = load("awkward_inertia.urdf");
  ASSERT_EQ(d.dof(), 7);
  EXPECT_TRUE(d.arm.joints[2].continuous);
  EXPECT_TRUE(d.arm.joints[6].continuous);
  EXPECT_FALSE(d.arm.joints[0].continuous);
  EXPECT_FALSE(d.arm.joints[2].limited());
  EXPECT_TRUE(d.arm.withinLimits(control::JointVector::Constant(7, 0.0)));
  EXPECT_TRUE(anyWarning(d.warnings, "link 'link4') has no mass"));
  EXPECT_TRUE(anyWarning(d.warnings, "link 'link6') has no mass"));
  // the off-diagonal terms survive: link1's tensor, rotated by its inertial rpy, is not diagonal
  const Eigen::Matrix3d I = d.bodies[0].inertial.I_C_B;
  EXPECT_GT(std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2)), 1e-6);
  // the generated model gives the massless bodies a stand-in, so that MuJoCo accepts them
  ArmMjcfOptions o;
  o.q_servo = control::JointVector::Zero(7);
  const ArmMjcf m = generateArmMjcf(d, o);
  EXPECT_NE(m.bodies.find("limited=\"false\""), std::string::npos);
  // full tensors (off-diagonal, or rotated by the inertial rpy) go in as principal axes
  EXPECT_TRUE(std::regex_search(m.bodies, std::regex("<inertial [^>]*mass=\"[^\"]*\" quat=\"[^\"]*\" diaginertia=")));
}

TEST(RobotLoader, CombineMovesInertiasToTheCommonCentreOfMass) {
  // two 1 kg point masses 0.2 m apart along x: the centre in the middle, I_yy = I_zz = 2 * 0.1^2
  Inertial a, b;
  a.mass = 1.0;
  b.mass = 1.0;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.2, 0, 0);
  const Inertial c = combine(a, b, X);
  EXPECT_DOUBLE_EQ(c.mass, 2.0);
  EXPECT_NEAR((c.p_BC - Eigen::Vector3d(0.1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(c.I_C_B(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(c.I_C_B(1, 1), 0.02, 1e-15);
  EXPECT_NEAR(c.I_C_B(2, 2), 0.02, 1e-15);
}

TEST(RobotLoader, MeshesResolveThroughPackagePathsAndTheMissingOnesAreWarnedAbout) {
  // package://fake_arm_description/... from the URDF's own folder (no package_path given)
  const RobotDescription d = load("awkward_meshes.urdf");
  ASSERT_EQ(d.dof(), 6);
  int meshes = 0, resolved = 0;
  for (const auto& b : d.bodies) {
    for (const auto& g : b.geoms) {
      if (g.type != LinkGeom::Type::Mesh) continue;
      ++meshes;
      if (!g.mesh_path.empty()) {
        ++resolved;
        EXPECT_TRUE(std::filesystem::path(g.mesh_path).is_absolute()) << g.mesh_path;
      }
    }
  }
  EXPECT_GE(meshes, 5);
  EXPECT_EQ(resolved, meshes - 1);  // all but missing.stl
  ArmMjcfOptions o;
  o.q_servo = control::JointVector::Zero(6);
  const ArmMjcf m = generateArmMjcf(d, o);
  EXPECT_TRUE(anyWarning(m.warnings, "mesh 'package://fake_arm_description/meshes/missing.stl' of link 'link2' was not found"));
  EXPECT_TRUE(anyWarning(m.warnings, "link4.dae' of link 'link4' is a .dae file"));
  EXPECT_TRUE(anyWarning(m.warnings, "link1.stl' of link 'link1' is an ASCII STL"));
  // the loadable ones become assets, by absolute path
  EXPECT_NE(m.assets.find("/fake_arm_description/meshes/link5.stl\""), std::string::npos) << m.assets;
  EXPECT_NE(m.assets.find("/meshes_rel/link3.obj\""), std::string::npos) << m.assets;
  EXPECT_EQ(m.assets.find("missing.stl"), std::string::npos);
  // and, replaced all at once, none is left
  o.meshes_as_stand_ins = true;
  EXPECT_TRUE(generateArmMjcf(d, o).assets.empty());
}

TEST(RobotLoader, PackagePathAndRosPackagePathAreSearched) {
  const std::string uri = "package://fake_arm_description/meshes/link5.stl";
  const std::string elsewhere = "/nonexistent/robot.urdf";  // no folder to fall back on
  EXPECT_EQ(resolveMeshPath(uri, elsewhere, {}), "");
  const std::string found = resolveMeshPath(uri, elsewhere, {kFixtures});
  EXPECT_NE(found.find("fake_arm_description/meshes/link5.stl"), std::string::npos) << found;
  // a package_path entry that is the package folder itself
  EXPECT_EQ(resolveMeshPath(uri, elsewhere, {kFixtures + "fake_arm_description"}), found);
  ::setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + kFixtures).c_str(), 1);
  EXPECT_EQ(resolveMeshPath(uri, elsewhere, {}), found);
  ::unsetenv("ROS_PACKAGE_PATH");
  // relative to the URDF's folder, and file://
  EXPECT_NE(resolveMeshPath("meshes_rel/link3.obj", kFixtures + "x.urdf", {}), "");
  EXPECT_EQ(resolveMeshPath("file://" + found, elsewhere, {}), found);
}

// docs/robots.md: robot.package_path first, then ROS_PACKAGE_PATH, then the URDF's own folder
// and its parents; three copies of one package, one in each place, tell which was taken
TEST(RobotLoader, MeshLookupTakesPackagePathThenRosPackagePathThenTheUrdfsFolders) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(::testing::TempDir()) / "rcmsim_mesh_order";
  fs::remove_all(root);
  for (const char* where : {"given", "ros", "urdf_dir"}) {
    fs::create_directories(root / where / "fake_arm_description/meshes");
    fs::copy_file(kFixtures + "fake_arm_description/meshes/link5.stl",
                  root / where / "fake_arm_description/meshes/link5.stl");
  }
  const std::string uri = "package://fake_arm_description/meshes/link5.stl";
  const std::string urdf = (root / "urdf_dir/arm.urdf").string();
  const auto taken = [&](const std::vector<std::string>& package_path) {
    const std::string p = resolveMeshPath(uri, urdf, package_path);
    for (const char* where : {"given", "ros", "urdf_dir"}) {
      if (p.find("/" + std::string(where) + "/") != std::string::npos) return std::string(where);
    }
    return "(none: " + p + ")";
  };
  // the caller's ROS_PACKAGE_PATH is put back however the test ends
  struct RestoreEnv {
    std::optional<std::string> saved;
    RestoreEnv() {
      if (const char* v = std::getenv("ROS_PACKAGE_PATH")) saved = v;
    }
    ~RestoreEnv() {
      if (saved) {
        ::setenv("ROS_PACKAGE_PATH", saved->c_str(), 1);
      } else {
        ::unsetenv("ROS_PACKAGE_PATH");
      }
    }
  } restore;
  ::setenv("ROS_PACKAGE_PATH", (root / "ros").c_str(), 1);
  EXPECT_EQ(taken({(root / "given").string()}), "given");
  EXPECT_EQ(taken({}), "ros");
  ::unsetenv("ROS_PACKAGE_PATH");
  EXPECT_EQ(taken({}), "urdf_dir");
  fs::remove_all(root);
}

TEST(RobotLoader, ABranchingTreeNeedsTipLinkAndKeepsItsFingersWelded) {
  try {
    load("branching_gripper.urdf");
    FAIL() << "a branching tree loaded without tip_link";
  } catch (const UrdfError& e) {
    EXPECT_NE(std::string(e.what()).find("set robot.tip_link"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("branching_gripper.urdf"), std::string::npos) << e.what();
  }
  const RobotDescription d = load("branching_gripper.urdf", "hand");
  EXPECT_EQ(d.dof(), 7);
  EXPECT_TRUE(anyWarning(d.warnings, "(prismatic) is off the chain"));
}

// docs/robots.md: a capsule standing in for a mesh runs from the body origin to the next
// joint, of radius a tenth of that length clamped to 15-50 mm
TEST(RobotLoader, AStandInCapsuleRunsToTheNextJointWithATenthOfItsLengthAsRadius) {
  const RobotDescription d = load("awkward_meshes.urdf");
  ArmMjcfOptions o;
  o.q_servo = control::JointVector::Zero(d.dof());
  o.meshes_as_stand_ins = true;
  const ArmMjcf m = generateArmMjcf(d, o);
  const std::regex capsule("type=\"capsule\" fromto=\"0 0 0 ([^ ]+) ([^ ]+) ([^\"]+)\" size=\"([^\"]+)\"");
  int n = 0;
  for (auto it = std::sregex_iterator(m.bodies.begin(), m.bodies.end(), capsule); it != std::sregex_iterator(); ++it) {
    const Eigen::Vector3d to(std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]));
    const double r = std::stod((*it)[4]);
    EXPECT_DOUBLE_EQ(r, std::clamp(0.1 * to.norm(), 0.015, 0.05)) << (*it)[0];
    ++n;
  }
  EXPECT_GE(n, 3);
  // each ends at the next joint's origin: the capsule of the first moving body ends at joint 2
  const std::size_t b = m.bodies.find("<body name=\"link1\"");
  std::smatch first;
  const std::string rest = m.bodies.substr(b);
  ASSERT_TRUE(std::regex_search(rest, first, capsule));
  const Eigen::Vector3d to(std::stod(first[1]), std::stod(first[2]), std::stod(first[3]));
  EXPECT_LT((to - d.arm.joints[1].X_PJ.translation()).norm(), 1e-15);
}

// docs/robots.md: a moving body without mass gets the stand-in 0.01 kg and 1e-5 kg m^2, and a
// tensor that is not physical is raised to the nearest one MuJoCo accepts, with a warning
TEST(RobotLoader, StandInMassesAndNonPhysicalTensorsAreWhatTheDocsSay) {
  const RobotDescription d = load("awkward_inertia.urdf");
  ArmMjcfOptions o;
  o.q_servo = control::JointVector::Zero(7);
  const ArmMjcf m = generateArmMjcf(d, o);
  // link4 (mass 0) and link6 (no <inertial>): the stand-in, isotropic, so written as it is
  for (const char* link : {"link4", "link6"}) {
    const std::size_t at = m.bodies.find("<body name=\"" + std::string(link) + "\"");
    ASSERT_NE(at, std::string::npos) << link;
    const std::size_t in = m.bodies.find("<inertial ", at);
    const std::string line = m.bodies.substr(in, m.bodies.find('\n', in) - in);
    EXPECT_NE(line.find("mass=\"0.01\""), std::string::npos) << line;
    EXPECT_NE(line.find("fullinertia=\"1.0000000000000001e-05 1.0000000000000001e-05 1.0000000000000001e-05 0 0 0\""),
              std::string::npos)
        << line;
  }
  // link1 of awkward_order given ixx = 1 > iyy + izz = 0.2 kg m^2
  std::ifstream in(kFixtures + "awkward_order.urdf");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string tensor = "ixx=\"0.00308333\" ixy=\"0\" ixz=\"0\" iyy=\"0.00308333\" iyz=\"0\" izz=\"0.002\"";
  ASSERT_NE(text.find(tensor), std::string::npos);
  text.replace(text.find(tensor), tensor.size(), "ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"");
  RobotSource src;
  src.urdf_path = "raised.urdf";
  src.tip_link = "tool0";
  const RobotDescription r = loadRobotDescriptionFromString(text, src);
  const ArmMjcf rm = generateArmMjcf(r, o);
  EXPECT_TRUE(anyWarning(rm.warnings, "raised.urdf: warning: the inertia of link 'link1' is not physical")) << rm.warnings.size();
  // what is written satisfies MuJoCo's triangle rule: the largest moment equals the sum of the others
  const std::size_t b = rm.bodies.find("<body name=\"link1\"");
  const std::size_t f = rm.bodies.find("fullinertia=\"", b) + 13;
  std::istringstream moments(rm.bodies.substr(f, rm.bodies.find('"', f) - f));
  double a1 = 0, a2 = 0, a3 = 0;
  moments >> a1 >> a2 >> a3;
  EXPECT_DOUBLE_EQ(a1, a2 + a3) << a1 << " " << a2 << " " << a3;
  EXPECT_DOUBLE_EQ(a2, 0.1);
}

struct BadUrdf {
  const char* file;
  const char* element;  // what the message must name besides the file
};

class BadUrdfTest : public ::testing::TestWithParam<BadUrdf> {};

TEST_P(BadUrdfTest, IsRefusedInOneLineNamingTheFileAndTheElement) {
  const BadUrdf& c = GetParam();
  try {
    load(c.file);
    FAIL() << c.file << " loaded";
  } catch (const UrdfError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(what.rfind(kFixtures + c.file, 0), 0u) << what;
    EXPECT_NE(what.find(c.element), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, BadUrdfTest,
    ::testing::Values(BadUrdf{"bad_no_chain.urdf", "no chain of moving joints from link 'base'"},
                      BadUrdf{"bad_branch.urdf", "the tree branches at link 'base'"},
                      BadUrdf{"bad_five_joints.urdf", "has 5 moving joints; rcmsim needs 6 or 7"},
                      BadUrdf{"bad_prismatic.urdf", "joint 'joint4' is prismatic"},
                      BadUrdf{"bad_cycle.urdf", "link 'link3' is the child of two joints"},
                      BadUrdf{"bad_nan.urdf", "(a non-finite number in joint 'joint4')"},
                      BadUrdf{"bad_not_xml.urdf", "not a valid URDF"},
                      BadUrdf{"bad_inf.urdf", "(a non-finite number in joint 'joint2')"},
                      BadUrdf{"bad_zero_velocity.urdf", "joint 'joint5': <limit velocity> must be > 0 rad/s"},
                      BadUrdf{"bad_eight_joints.urdf", "has more than 7 moving joints (at joint 'joint8')"},
                      BadUrdf{"bad_floating.urdf", "joint 'joint4' is floating"}),
    [](const ::testing::TestParamInfo<BadUrdf>& info) {
      std::string n = info.param.file;
      return n.substr(0, n.find('.'));
    });

TEST(RobotLoader, ServoGainsGiveEveryJointTheSameBandwidth) {
  RobotSource src;
  src.urdf_path = std::string(RCMSIM_MODEL_DIR) + "/ur5e.urdf";
  const RobotDescription d = loadRobotDescription(src);
  ArmMjcfOptions o;
  o.q_servo = control::JointVector::Constant(6, 0.3);
  o.servo_bandwidth = 1500.0;
  const ArmMjcf m = generateArmMjcf(d, o);
  ASSERT_EQ(m.kv.size(), 6u);
  // kv_i / (M_ii + armature) is the bandwidth, and M_ii comes from the bodies, so it differs
  // from joint to joint: the base joint carries the whole arm, the last one only its flange
  const std::vector<double> M = jointInertiaDiagonal(d, o.q_servo);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(m.kv[i] / (M[i] + o.armature), 1500.0, 1e-9);
  EXPECT_GT(M[0], 10.0 * M[5]);
}

}  // namespace
}  // namespace rcmsim::description
