// findInitialConfiguration() (robot.initial_q: auto, docs/robots.md): the start it finds meets
// every requirement it states, is the same to the bit on every call, and gives a continuous
// joint an angle in [-pi, pi].
#include "rcmsim/control/initial_configuration.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>

#include "control_test_support.hpp"
#include "rcmsim/control/kinematics.hpp"
#include "rcmsim/description/urdf_loader.hpp"

namespace rcmsim::control {
namespace {

struct Case {
  const char* name;
  std::string urdf;
  Eigen::Vector3d p_WR;
  Eigen::Vector3d n_W;
};

class InitialConfigurationTest : public ::testing::TestWithParam<Case> {};

TEST_P(InitialConfigurationTest, MeetsEveryRequirementAndIsTheSameOnEveryCall) {
  const Case& c = GetParam();
  const ArmModel arm = description::loadArmModelFromUrdf(c.urdf);
  ToolModel tool = test::defaultTool();
  InitialConfigurationRequest req;
  req.p_WR = c.p_WR;
  req.n_W = c.n_W.normalized();
  const InitialConfigurationResult a = findInitialConfiguration(arm, tool, req);
  const InitialConfigurationResult b = findInitialConfiguration(arm, tool, req);
  ASSERT_TRUE(a.found) << a.reason;
  ASSERT_TRUE(b.found);
  for (int i = 0; i < arm.dof; ++i) EXPECT_EQ(a.q[i], b.q[i]) << "joint " << i;  // to the bit
  std::printf("  %s: q =", c.name);
  for (int i = 0; i < arm.dof; ++i) std::printf(" %.4f", a.q[i]);
  std::printf(", standoff %.1f mm, clearance %.3f, sigma_min %.3f\n", a.standoff * 1e3, a.limit_clearance,
              a.sigma_min);
  // the tip at the standoff along the normal, the tool pointing into the body
  KinematicsData kin;
  forwardKinematics(arm, a.q, kin);
  const Eigen::Vector3d p_WT = kin.X_WF * tool.p_FT();
  const Eigen::Vector3d a_W = kin.X_WF.linear() * tool.axis_F;
  EXPECT_LT((p_WT - (req.p_WR + a.standoff * req.n_W)).norm(), 1e-9);
  EXPECT_LT((a_W + req.n_W).norm(), 1e-9);
  EXPECT_GE(a.standoff, req.standoff_min);
  EXPECT_LE(a.standoff, req.standoff_max);
  // every limited joint 5 % of its range inside, every continuous one in [-pi, pi]
  for (int i = 0; i < arm.dof; ++i) {
    const RevoluteJoint& j = arm.joints[i];
    if (j.limited()) {
      const double m = req.limit_margin * (j.q_max - j.q_min);
      EXPECT_GE(a.q[i], j.q_min + m * (1 - 1e-9)) << "joint " << i;
      EXPECT_LE(a.q[i], j.q_max - m * (1 - 1e-9)) << "joint " << i;
    } else {
      EXPECT_GE(a.q[i], -M_PI) << "continuous joint " << i;
      EXPECT_LE(a.q[i], M_PI) << "continuous joint " << i;
    }
  }
  // away from singularities, as reported
  ArmJacobian J_E;
  flangeJacobianFlange(arm, kin, J_E);
  const double sigma = Eigen::JacobiSVD<ArmJacobian>(J_E).singularValues()[5];
  EXPECT_GE(sigma, req.min_sigma);
  EXPECT_NEAR(sigma, a.sigma_min, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    Arms, InitialConfigurationTest,
    ::testing::Values(Case{"ur5e", RCMSIM_MODEL_DIR "/ur5e.urdf", {0.5, 0.1, 0.2}, {0, 0, 1}},
                      Case{"iiwa14", RCMSIM_MODEL_DIR "/iiwa14.urdf", {0.55, 0.0, 0.25}, {0, 0, 1}},
                      Case{"panda_tilted", RCMSIM_MODEL_DIR "/arm.urdf", {0.5, 0.05, 0.3}, {0.3, 0, 1}},
                      // joints 3 and 7 continuous
                      Case{"awkward_inertia", RCMSIM_TEST_DIR "/description/urdf/awkward_inertia.urdf",
                           {0.3, 0.05, 0.25}, {0.2, 0.1, 1}},
                      // its zero wrist lines up joints 2, 3, 4 and 6 (no lateral offsets): the
                      // mid-range start is singular, and the search from it ends on a solution
                      // that keeps them lined up (sigma_min 0); the seeded starts without the
                      // pull find one that is not (the CLI test's trocar, base at the origin)
                      Case{"aligned_wrist", RCMSIM_TEST_DIR "/description/urdf/awkward_meshes.urdf",
                           {0.31477, 0.0, -0.0893}, {0, 0, 1}},
                      // where the search ends joint 3 at -7.47 rad, unwrapped (before the fix)
                      Case{"awkward_inertia_wraps", RCMSIM_TEST_DIR "/description/urdf/awkward_inertia.urdf",
                           {0.1, -0.3, 0.2}, {0, 0, 1}}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace rcmsim::control

