// Cross-checks the arm MJCF that rcmsim generates from a URDF against the model that MuJoCo's
// own URDF compiler builds from the same file: body poses, joint axes and anchors, limits,
// damping and friction, the mass properties of every moving body, and the joint-space inertia
// qM, at seeded random configurations, on every shipped arm and the test fixtures.
//
// The two sides share nothing but the URDF text: MuJoCo parses it with its own reader (rpy,
// inertial origins, fixed-joint fusion), while rcmsim parses it with urdfdom, merges the links
// and writes MJCF. So a dropped inertial rotation, a swapped axis component or a lost damping
// shows here, where the kinematics cross-check (which compares the generated MJCF with the same
// parsed description) cannot see it.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "mujoco_fixture.hpp"
#include "rcmsim/control/kinematics.hpp"
#include "rcmsim/description/arm_mjcf.hpp"
#include "rcmsim/description/robot_loader.hpp"
#include "rcmsim/sim/world_loader.hpp"

namespace rcmsim::sim {
namespace {

constexpr double kPoseTol = 1e-12;     // m, and the Frobenius norm of a rotation difference
constexpr double kMassTol = 1e-12;     // kg
constexpr double kInertiaTol = 1e-12;  // kg m^2 (entries of the world inertia tensor, and of qM)
// MuJoCo 2.2.2 compiles an inertia that is not diagonal in the link frame (an inertial rpy, a
// tensor with off-diagonal terms, links fused by fixed joints) through a Jacobi iteration that
// stops when the off-diagonal falls below 1e-12 kg m^2 absolute; that leaves errors up to about
// 3e-9 kg m^2 in its own compiled tensor (measured here against the exact one, and 7e-9 in qM).
// Where the URDF makes MuJoCo do that, the native comparison of inertia and qM can be no tighter
// than this. Every other quantity, and rcmsim's own compiled model against the exact tensor, stay
// at 1e-12 (rcmsim writes a full tensor as its principal axes, computed exactly). Dropping an
// inertial rpy moves these fixtures' tensors by 1e-4 kg m^2 or more.
constexpr double kNativeEig3Tol = 2e-8;  // kg m^2
constexpr int kConfigurations = 16;

std::string readText(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The URDF both compilers read: the geometry removed (meshes need files and MuJoCo strips their
// paths; only kinematics and mass properties are compared), and every link without mass given
// one, the same on both sides (MuJoCo refuses a moving body without mass; rcmsim's own stand-in
// for it is tested in cli_robot_test).
std::string comparableUrdf(const std::string& text) {
  // comments first: a fixture's comment may name an element ("no <inertial>")
  std::string s = std::regex_replace(text, std::regex("<!--[\\s\\S]*?-->"), "");
  s = std::regex_replace(s, std::regex("<visual[\\s\\S]*?</visual>"), "");
  s = std::regex_replace(s, std::regex("<collision[\\s\\S]*?</collision>"), "");
  const std::string stand_in =
      "<inertial><origin xyz=\"0.01 0.02 0.03\" rpy=\"0.3 0.2 0.1\"/><mass value=\"0.05\"/>"
      "<inertia ixx=\"2e-5\" ixy=\"0\" ixz=\"0\" iyy=\"3e-5\" iyz=\"0\" izz=\"4e-5\"/></inertial>";
  // links do not nest, so each <link ...>...</link> or <link .../> is one match
  const std::regex link_re("<link\\s+name=\"([^\"]+)\"\\s*(/>|>([\\s\\S]*?)</link>)");
  std::string out;
  std::size_t last = 0;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), link_re); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    out += s.substr(last, static_cast<std::size_t>(m.position(0)) - last);
    const std::string body = m[3].str();
    const bool massless = body.find("<inertial") == std::string::npos ||
                          std::regex_search(body, std::regex("<mass\\s+value=\"0(\\.0*)?\""));
    if (massless) {
      out += "<link name=\"" + m[1].str() + "\">" + stand_in + "</link>";
    } else {
      out += m[0].str();
    }
    last = static_cast<std::size_t>(m.position(0) + m.length(0));
  }
  out += s.substr(last);
  return out;
}

struct ArmCase {
  std::string name;
  std::string urdf;
  std::string tip_link;
  bool native_eig3{false};  ///< MuJoCo's own compile diagonalises a tensor (see kNativeEig3Tol)
};

std::vector<ArmCase> armCases() {
  const std::string models = RCMSIM_MODEL_DIR;
  const std::string fixtures = std::string(RCMSIM_TEST_DIR) + "/description/urdf/";
  return {
      // MuJoCo's URDF reader turns an inertial rpy or an off-diagonal tensor into a full tensor
      // in the link frame, and so does fusing links: then it diagonalises (kNativeEig3Tol)
      {"panda", models + "/arm.urdf", "", true},
      {"iiwa14", models + "/iiwa14.urdf", "", true},
      {"ur5e", models + "/ur5e.urdf", "", true},
      {"awkward_axes", fixtures + "awkward_axes.urdf", "", true},
      {"awkward_inertia", fixtures + "awkward_inertia.urdf", "", true},
      {"awkward_order", fixtures + "awkward_order.urdf", "tool0", true},
      {"awkward_extras", fixtures + "awkward_extras.urdf", "", true},
      {"awkward_meshes", fixtures + "awkward_meshes.urdf", "", true},
      // diagonal tensors at rpy 0, nothing fused with mass: MuJoCo's compile is exact
      {"branching_gripper", fixtures + "branching_gripper.urdf", "hand", false},
  };
}

// Mass properties of a group of bodies in the world frame: mass, centre of mass, and the inertia
// tensor about that centre.
struct WorldInertia {
  double mass{0.0};
  Eigen::Vector3d c_W{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d I_W{Eigen::Matrix3d::Zero()};
};

// For each arm joint (by name), the bodies that move rigidly with it: its own body, and every
// descendant reached without crossing another arm joint (MuJoCo keeps an off-chain finger as a
// body of its own; rcmsim welds it into the tip). The mass properties of that group, at the
// current mjData.
std::vector<WorldInertia> groupInertias(const mjModel* m, const mjData* d, const std::vector<int>& arm_bodies) {
  std::vector<WorldInertia> out(arm_bodies.size());
  for (int b = 1; b < m->nbody; ++b) {
    int a = b, group = -1;
    while (a > 0 && group < 0) {
      for (std::size_t k = 0; k < arm_bodies.size(); ++k) {
        if (arm_bodies[k] == a) group = static_cast<int>(k);
      }
      a = m->body_parentid[a];
    }
    if (group < 0) continue;  // the base, welded to the world
    const double mb = m->body_mass[b];
    const Eigen::Vector3d c(d->xipos + 3 * b);
    Eigen::Matrix3d R;
    for (int k = 0; k < 9; ++k) R(k / 3, k % 3) = d->ximat[9 * b + k];
    const Eigen::Vector3d diag(m->body_inertia + 3 * b);
    // every body's inertia about the world origin, then moved to the group's centre below
    WorldInertia& g = out[static_cast<std::size_t>(group)];
    g.I_W += R * diag.asDiagonal() * R.transpose() + mb * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    g.c_W += mb * c;
    g.mass += mb;
  }
  for (WorldInertia& g : out) {
    if (g.mass > 0.0) g.c_W /= g.mass;
    g.I_W -= g.mass * (g.c_W.squaredNorm() * Eigen::Matrix3d::Identity() - g.c_W * g.c_W.transpose());
  }
  return out;
}

class UrdfNativeCrossCheckTest : public test::MujocoTest, public ::testing::WithParamInterface<ArmCase> {};

TEST_P(UrdfNativeCrossCheckTest, GeneratedArmEqualsWhatMujocoCompilesFromTheSameUrdf) {
  const ArmCase& c = GetParam();
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / ("urdf_native_" + c.name);
  std::filesystem::create_directories(dir);
  const std::string urdf = (dir / (c.name + ".urdf")).string();
  {
    std::ofstream f(urdf);
    f << comparableUrdf(readText(c.urdf));
  }

  // MuJoCo's own compile of the URDF
  MjModelPtr native = loadModelFromFile(urdf);
  MjDataPtr dn = makeData(native.get());

  // rcmsim's: loader + generator, in a minimal model with the world template's compiler settings
  description::RobotSource src;
  src.urdf_path = urdf;
  src.tip_link = c.tip_link;
  const description::RobotDescription desc = description::loadRobotDescription(src);
  const int n = desc.dof();
  description::ArmMjcfOptions o;
  o.q_servo = control::JointVector::Zero(n);
  o.armature = 0.0;  // MuJoCo's URDF compiler adds none
  const description::ArmMjcf arm = description::generateArmMjcf(desc, o);
  std::string bodies = arm.bodies;
  bodies.replace(bodies.find("${tool_body}"), std::string("${tool_body}").size(), "");
  const std::string xml = "<mujoco model=\"generated\">\n"
                          "  <compiler angle=\"radian\" autolimits=\"false\" inertiafromgeom=\"auto\"/>\n"
                          "  <default>\n"
                          "    <default class=\"rcmsim_arm_visual\"><geom contype=\"0\" conaffinity=\"0\"/></default>\n"
                          "    <default class=\"rcmsim_arm_collision\"><geom contype=\"0\" conaffinity=\"0\"/></default>\n"
                          "  </default>\n"
                          "  <asset>\n" + arm.assets + "  </asset>\n"
                          "  <worldbody>\n" + bodies + "  </worldbody>\n</mujoco>\n";
  MjModelPtr gen = loadModelFromString(xml, c.name + " (generated)");
  MjDataPtr dg = makeData(gen.get());

  // the arm joints, matched by name (a URDF name that is reserved in the world gets "urdf_")
  std::vector<int> jn(n), jg(n), bn(n), bg(n);
  for (int i = 0; i < n; ++i) {
    jn[i] = mj_name2id(native.get(), mjOBJ_JOINT, desc.arm.joints[i].name.c_str());
    jg[i] = mj_name2id(gen.get(), mjOBJ_JOINT, arm.joint_names[i].c_str());
    ASSERT_GE(jn[i], 0) << desc.arm.joints[i].name;
    ASSERT_GE(jg[i], 0) << arm.joint_names[i];
    bn[i] = native->jnt_bodyid[jn[i]];
    bg[i] = gen->jnt_bodyid[jg[i]];
    // static properties
    EXPECT_EQ(native->jnt_type[jn[i]], gen->jnt_type[jg[i]]) << desc.arm.joints[i].name;
    EXPECT_EQ(native->jnt_limited[jn[i]], gen->jnt_limited[jg[i]]) << desc.arm.joints[i].name;
    if (native->jnt_limited[jn[i]]) {
      EXPECT_EQ(native->jnt_range[2 * jn[i]], gen->jnt_range[2 * jg[i]]) << desc.arm.joints[i].name;
      EXPECT_EQ(native->jnt_range[2 * jn[i] + 1], gen->jnt_range[2 * jg[i] + 1]) << desc.arm.joints[i].name;
    }
    const int vn = native->jnt_dofadr[jn[i]], vg = gen->jnt_dofadr[jg[i]];
    EXPECT_NEAR(native->dof_damping[vn], gen->dof_damping[vg], 1e-15) << desc.arm.joints[i].name << " damping";
    EXPECT_NEAR(native->dof_frictionloss[vn], gen->dof_frictionloss[vg], 1e-15) << desc.arm.joints[i].name << " friction";
    EXPECT_EQ(gen->dof_armature[vg], 0.0);
  }

  std::mt19937 rng(20261218u);
  std::printf("  %s: seed 20261218, %d configurations, %d arm joints\n", c.name.c_str(), kConfigurations, n);
  double max_pose = 0.0, max_axis = 0.0, max_mass = 0.0, max_com = 0.0, max_I = 0.0, max_qM = 0.0;
  // each model's world inertias against the exact ones of rcmsim's parse (R I_C R^T)
  double max_exact_native = 0.0, max_exact_gen = 0.0;
  double max_Mii = 0.0;  // jointInertiaDiagonal against the generated model's qM diagonal
  std::vector<mjtNum> Mn(native->nv * native->nv), Mg(gen->nv * gen->nv);
  for (int s = 0; s < kConfigurations; ++s) {
    mj_resetData(native.get(), dn.get());
    mj_resetData(gen.get(), dg.get());
    for (int i = 0; i < n; ++i) {
      const control::RevoluteJoint& j = desc.arm.joints[i];
      std::uniform_real_distribution<double> u(j.limited() ? j.q_min : -M_PI, j.limited() ? j.q_max : M_PI);
      const double q = u(rng);
      dn->qpos[native->jnt_qposadr[jn[i]]] = q;
      dg->qpos[gen->jnt_qposadr[jg[i]]] = q;
    }
    for (auto [m, d] : {std::pair{native.get(), dn.get()}, std::pair{gen.get(), dg.get()}}) {
      mj_kinematics(m, d);
      mj_comPos(m, d);
      mj_crb(m, d);
    }
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d pn(dn->xpos + 3 * bn[i]), pg(dg->xpos + 3 * bg[i]);
      Eigen::Matrix3d Rn, Rg;
      for (int k = 0; k < 9; ++k) {
        Rn(k / 3, k % 3) = dn->xmat[9 * bn[i] + k];
        Rg(k / 3, k % 3) = dg->xmat[9 * bg[i] + k];
      }
      max_pose = std::max({max_pose, (pn - pg).norm(), (Rn - Rg).norm()});
      const Eigen::Vector3d an(dn->xaxis + 3 * jn[i]), ag(dg->xaxis + 3 * jg[i]);
      const Eigen::Vector3d on(dn->xanchor + 3 * jn[i]), og(dg->xanchor + 3 * jg[i]);
      max_axis = std::max({max_axis, (an - ag).norm(), (on - og).norm()});
    }
    const std::vector<WorldInertia> gn = groupInertias(native.get(), dn.get(), bn);
    const std::vector<WorldInertia> gg = groupInertias(gen.get(), dg.get(), bg);
    {
      control::JointVector q(n);
      for (int i = 0; i < n; ++i) q[i] = dg->qpos[gen->jnt_qposadr[jg[i]]];
      control::KinematicsData kin;
      control::forwardKinematics(desc.arm, q, kin);
      for (int i = 0; i < n; ++i) {
        const Eigen::Matrix3d R = kin.X_WJ[i].linear();
        const Eigen::Matrix3d I = R * desc.bodies[i].inertial.I_C_B * R.transpose();
        max_exact_native = std::max(max_exact_native, (gn[i].I_W - I).cwiseAbs().maxCoeff());
        max_exact_gen = std::max(max_exact_gen, (gg[i].I_W - I).cwiseAbs().maxCoeff());
      }
    }
    for (int i = 0; i < n; ++i) {
      max_mass = std::max(max_mass, std::abs(gn[i].mass - gg[i].mass));
      max_com = std::max(max_com, (gn[i].c_W - gg[i].c_W).norm());
      max_I = std::max(max_I, (gn[i].I_W - gg[i].I_W).cwiseAbs().maxCoeff());
    }
    // qM over the arm joints (MuJoCo keeps an off-chain joint; at its zero it adds nothing to
    // the arm's block, where rcmsim's weld is the same rigid body)
    mj_fullM(native.get(), Mn.data(), dn->qM);
    mj_fullM(gen.get(), Mg.data(), dg->qM);
    // the servo gains' M_ii (docs/robots.md: kv = bandwidth (M_ii + armature)) is MuJoCo's own
    // joint-space inertia diagonal of the arm (armature 0 here)
    {
      control::JointVector q(n);
      for (int i = 0; i < n; ++i) q[i] = dg->qpos[gen->jnt_qposadr[jg[i]]];
      const std::vector<double> M = description::jointInertiaDiagonal(desc, q);
      for (int i = 0; i < n; ++i) {
        const int v = gen->jnt_dofadr[jg[i]];
        max_Mii = std::max(max_Mii, std::abs(M[i] - Mg[v * gen->nv + v]));
      }
    }
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < n; ++k) {
        const int ni = native->jnt_dofadr[jn[i]], nk = native->jnt_dofadr[jn[k]];
        const int gi = gen->jnt_dofadr[jg[i]], gk = gen->jnt_dofadr[jg[k]];
        max_qM = std::max(max_qM, std::abs(Mn[ni * native->nv + nk] - Mg[gi * gen->nv + gk]));
      }
    }
  }
  std::printf("  %s: max differences: body pose %.3g, joint axis/anchor %.3g, mass %.3g kg, "
              "centre of mass %.3g m, inertia %.3g kg m^2, qM %.3g kg m^2; inertia against the "
              "exact tensor: MuJoCo's compile %.3g, rcmsim's %.3g kg m^2\n",
              c.name.c_str(), max_pose, max_axis, max_mass, max_com, max_I, max_qM, max_exact_native,
              max_exact_gen);
  const double native_tol = c.native_eig3 ? kNativeEig3Tol : kInertiaTol;
  RecordProperty("max_qM_difference", std::to_string(max_qM));
  RecordProperty("max_inertia_difference", std::to_string(max_I));
  EXPECT_LE(max_pose, kPoseTol);
  EXPECT_LE(max_axis, kPoseTol);
  EXPECT_LE(max_mass, kMassTol);
  EXPECT_LE(max_com, kPoseTol);
  EXPECT_LE(max_I, native_tol);
  EXPECT_LE(max_qM, native_tol);
  EXPECT_LE(max_exact_gen, kInertiaTol) << "rcmsim's compiled inertia is not the URDF's";
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  std::printf("  %s: servo-gain M_ii against MuJoCo's qM diagonal: %.3g kg m^2\n", c.name.c_str(), max_Mii);
  EXPECT_LE(max_Mii, kInertiaTol);
  if (!c.native_eig3) {
    EXPECT_LE(max_exact_native, kInertiaTol);
  }
}

INSTANTIATE_TEST_SUITE_P(Arms, UrdfNativeCrossCheckTest, ::testing::ValuesIn(armCases()),
                         [](const ::testing::TestParamInfo<ArmCase>& info) { return info.param.name; });

// the preprocessing above must not hide the properties being compared
TEST(ComparableUrdf, KeepsJointsAndInertialsAndGivesOnlyMasslessLinksAStandIn) {
  const std::string in =
      "<robot name=\"r\"><link name=\"a\"><visual><geometry><box size=\"1 1 1\"/></geometry></visual>"
      "<inertial><origin xyz=\"0 0 0\" rpy=\"0.1 0 0\"/><mass value=\"2\"/>"
      "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>"
      "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"1 0 0\"/></joint>"
      "<link name=\"b\"/><link name=\"c\"><inertial><mass value=\"0\"/></inertial></link></robot>";
  const std::string out = comparableUrdf(in);
  EXPECT_EQ(out.find("<visual"), std::string::npos);
  EXPECT_NE(out.find("rpy=\"0.1 0 0\"/><mass value=\"2\"/>"), std::string::npos);
  EXPECT_NE(out.find("<axis xyz=\"1 0 0\"/>"), std::string::npos);
  EXPECT_NE(out.find("<link name=\"b\"><inertial>"), std::string::npos);
  EXPECT_NE(out.find("<link name=\"c\"><inertial><origin xyz=\"0.01"), std::string::npos);
  EXPECT_EQ(out.find("<mass value=\"0\"/>"), std::string::npos);
}

}  // namespace
}  // namespace rcmsim::sim
