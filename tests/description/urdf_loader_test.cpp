#include "rcmsim/description/urdf_loader.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "rcmsim/control/kinematics.hpp"

namespace rcmsim::description {
namespace {

const std::string kArm = RCMSIM_MODEL_DIR "/arm.urdf";

TEST(UrdfLoader, ReadsTheShippedArmsSevenJointsAndLimits) {
  const control::ArmModel arm = loadArmModelFromUrdf(kArm);
  EXPECT_NO_THROW(arm.validate());
  // the Panda's published limits, as written in models/arm.urdf
  EXPECT_DOUBLE_EQ(arm.joints[0].q_min, -2.8973);
  EXPECT_DOUBLE_EQ(arm.joints[0].q_max, 2.8973);
  EXPECT_DOUBLE_EQ(arm.joints[1].q_min, -1.7628);
  EXPECT_DOUBLE_EQ(arm.joints[3].q_max, -0.0698);
  EXPECT_DOUBLE_EQ(arm.joints[0].qd_max, 2.175);
  EXPECT_DOUBLE_EQ(arm.joints[6].qd_max, 2.61);
  EXPECT_EQ(arm.joints[0].name, "joint1");
  EXPECT_EQ(arm.joints[6].name, "joint7");
  for (const auto& j : arm.joints) EXPECT_NEAR(j.axis_J.norm(), 1.0, 1e-12) << j.name;
}

// a two-link chain: too few revolute joints for the 7-DOF control core
const char* kShortChain = R"(<robot name="short">
  <link name="base"/><link name="l1"/><link name="flange"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="flange"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
</robot>)";

TEST(UrdfLoader, RefusesWhatIsNotASevenJointChainWithOneLineNamingTheSource) {
  try {
    loadArmModelFromUrdfString(kShortChain, "short.urdf");
    FAIL() << "expected UrdfError";
  } catch (const UrdfError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("short.urdf"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  EXPECT_THROW(loadArmModelFromUrdfString("<robot", "broken.urdf"), UrdfError);
  EXPECT_THROW(loadArmModelFromUrdf("/nonexistent/arm.urdf"), UrdfError);
  EXPECT_THROW(loadArmModelFromUrdf(kArm, "no_such_link"), UrdfError);
}


// docs/robots.md: the iiwa and UR5e files were written from published kinematics. Checked here
// against those numbers, computed independently: the iiwa's link lengths stacked at q = 0, and
// the UR5e's standard DH table (its link frames are the DH frames) at random configurations.
TEST(UrdfLoader, TheIiwaAndUr5eFollowTheirPublishedKinematics) {
  const control::ArmModel iiwa = loadArmModelFromUrdf(RCMSIM_MODEL_DIR "/iiwa14.urdf");
  control::KinematicsData kin;
  control::forwardKinematics(iiwa, control::JointVector::Zero(7), kin);
  std::printf("  iiwa14 flange at q = 0: %.6f %.6f %.6f m\n", kin.X_WF.translation().x(),
              kin.X_WF.translation().y(), kin.X_WF.translation().z());
  EXPECT_LT(kin.X_WF.translation().head<2>().norm(), 1e-12);
  EXPECT_NEAR(kin.X_WF.translation().z(), 0.36 + 0.42 + 0.40 + 0.126, 1e-9);

  const control::ArmModel ur = loadArmModelFromUrdf(RCMSIM_MODEL_DIR "/ur5e.urdf");
  ASSERT_EQ(ur.dof, 6);
  const double a[6] = {0, -0.425, -0.3922, 0, 0, 0};
  const double d[6] = {0.1625, 0, 0, 0.1333, 0.0997, 0.0996};
  const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  double worst = 0.0;
  for (int n = 0; n < 16; ++n) {
    control::JointVector q(6);
    for (int i = 0; i < 6; ++i) q[i] = std::sin(1.7 * n + 0.9 * i) * 2.0;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 6; ++i) {
      Eigen::Isometry3d A = Eigen::Isometry3d::Identity();
      A.linear() = (Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
      A.translation() = Eigen::Vector3d(a[i] * std::cos(q[i]), a[i] * std::sin(q[i]), d[i]);
      T = T * A;
    }
    control::forwardKinematics(ur, q, kin);
    worst = std::max({worst, (kin.X_WF.translation() - T.translation()).norm(), (kin.X_WF.linear() - T.linear()).norm()});
  }
  std::printf("  ur5e against its DH table: largest difference %.3g\n", worst);
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
}  // namespace rcmsim::description
