#include "rcmsim/control/joint_mapping.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "control_test_support.hpp"
#include "rcmsim/control/insertion_task.hpp"
#include "rcmsim/control/kinematics.hpp"

namespace rcmsim::control {
namespace {

class JointMappingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    arm = test::loadArm();
    q = test::defaultQ();
    forwardKinematics(arm, q, kin);
    flangeJacobianFlange(arm, kin, J);
  }
  // insertion geometry in the flange frame: tool along z, tip 30 mm past R
  Twist insertionTwist(const Eigen::Vector3d& v_t) const {
    InsertionStatus st;
    return InsertionTask::twist(v_t, ER - ET, ET, a, 1e-3, 0.1, st);
  }
  static Eigen::Vector3d lateralAtR(const Twist& tau, const Eigen::Vector3d& ER, const Eigen::Vector3d& a) {
    const Eigen::Vector3d v_R = tau.head<3>() + tau.tail<3>().cross(ER);
    return v_R - a.dot(v_R) * a;
  }
  ArmModel arm;
  JointVector q{JointVector::Zero(kTestArmDof)};
  KinematicsData kin;
  ArmJacobian J;
  const Eigen::Vector3d a{0, 0, 1};
  const Eigen::Vector3d ET{0, 0, 0.2};
  const Eigen::Vector3d ER{0, 0, 0.17};
};

TEST_F(JointMappingTest, LdltAndSvdMethodsComputeTheSameLawIncludingNearSingularities) {
  // the Ldlt method skips the eigenvalues when its lower bound on sigma_min is above the
  // threshold; the Svd method always uses the exact sigma_min: both must agree everywhere
  auto rng = test::seededRng(611);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  JointMappingSettings ldlt, svd;
  svd.method = JointMappingMethod::Svd;
  int damped = 0;
  for (int trial = 0; trial < 400; ++trial) {
    JointVector qr{JointVector::Zero(kTestArmDof)};
    for (int i = 0; i < kTestArmDof; ++i) {
      qr[i] = arm.joints[i].q_min + unit(rng) * (arm.joints[i].q_max - arm.joints[i].q_min);
    }
    if (trial % 4 == 0) qr[3] = -0.07, qr[5] = 0.0;  // near the elbow / wrist singularities
    KinematicsData k;
    ArmJacobian Jr;
    forwardKinematics(arm, qr, k);
    flangeJacobianFlange(arm, k, Jr);
    Twist tau;
    tau << 0.01 * test::randomVector(rng), 0.05 * test::randomVector(rng);
    JointVector qd_l, qd_s;
    const JointMappingResult rl = JointMapping::map(arm, Jr, tau, qr, ldlt, qd_l);
    const JointMappingResult rs = JointMapping::map(arm, Jr, tau, qr, svd, qd_s);
    EXPECT_NEAR(rl.damping, rs.damping, 1e-9) << "trial " << trial;
    EXPECT_LT((qd_l - qd_s).norm(), 1e-8 * (1.0 + qd_s.norm())) << "trial " << trial;
    EXPECT_LE(rl.sigma_min, rs.sigma_min + 1e-9) << "the Ldlt sigma_min is exact or a lower bound";
    damped += rs.damping > 0.0;
  }
  EXPECT_GT(damped, 10) << "the sample must exercise the damped branch";
}

TEST_F(JointMappingTest, JointVelocitiesRealiseTheTwistWhenNoLimitBinds) {
  auto rng = test::seededRng(601);
  JointMappingSettings s;
  for (int trial = 0; trial < 20; ++trial) {
    Twist tau;
    tau.head<3>() = test::randomVector(rng, 0.01);
    tau.tail<3>() = test::randomVector(rng, 0.1);
    JointVector qd{JointVector::Zero(kTestArmDof)};
    const JointMappingResult r = JointMapping::map(arm, J, tau, q, s, qd);
    ASSERT_EQ(r.damping, 0.0) << "sigma_min " << r.sigma_min;
    ASSERT_EQ(r.scale, 1.0);
    EXPECT_LT((J * qd - tau).norm(), test::Tol::kExact * tau.norm()) << "trial " << trial;
  }
}

TEST_F(JointMappingTest, SelfMotionPullsTowardsMidRangeWithoutChangingTheTwist) {
  JointMappingSettings with, without;
  without.joint_limit_gain = 0.0;
  with.joint_limit_gain = 1.0;
  const Twist tau = Twist::Zero();
  JointVector qd0, qd1;
  JointMapping::map(arm, J, tau, q, without, qd0);
  JointMapping::map(arm, J, tau, q, with, qd1);
  EXPECT_EQ(qd0.norm(), 0.0);
  EXPECT_GT(qd1.norm(), 1e-3);
  EXPECT_LT((J * qd1).norm(), 1e-13);
  // the self-motion reduces the distance to mid-range (first order)
  const JointVector mid = 0.5 * (arm.lowerLimits() + arm.upperLimits());
  EXPECT_LT((q - mid).dot(qd1), 0.0);
}

// docs/robots.md: the joint-limit avoidance leaves a continuous joint alone (it has no
// mid-range). With a zero Jacobian the whole joint space is the null space, so the command is
// the pull itself: -gain (q - mid) on a limited joint, 0 on a continuous one.
TEST_F(JointMappingTest, TheMidRangePullLeavesContinuousJointsAlone) {
  ArmModel mixed = arm;
  for (int i : {2, 6}) {
    mixed.joints[i].q_min = -std::numeric_limits<double>::infinity();
    mixed.joints[i].q_max = std::numeric_limits<double>::infinity();
    mixed.joints[i].continuous = true;
    ASSERT_FALSE(mixed.joints[i].limited());
  }
  JointMappingSettings with;
  with.joint_limit_gain = 0.5;
  JointVector qd;
  JointMapping::map(mixed, ArmJacobian::Zero(6, kTestArmDof), Twist::Zero(), q, with, qd);
  ASSERT_TRUE(qd.allFinite());
  for (int i = 0; i < kTestArmDof; ++i) {
    const RevoluteJoint& j = mixed.joints[i];
    if (j.limited()) {
      EXPECT_NEAR(qd[i], -0.5 * (q[i] - 0.5 * (j.q_min + j.q_max)), 1e-12) << "joint " << i;
    } else {
      EXPECT_EQ(qd[i], 0.0) << "continuous joint " << i;
    }
  }
  EXPECT_GT(qd.norm(), 1e-3);  // the limited joints are pulled
}

TEST_F(JointMappingTest, UniformScalingKeepsTheShaftFromSlidingAtR) {
  JointMappingSettings s;
  const Twist tau = insertionTwist(Eigen::Vector3d(0.8, -0.5, 0.3));  // far too fast
  ASSERT_LT(lateralAtR(tau, ER, a).norm(), 1e-12 * tau.norm());
  JointVector qd{JointVector::Zero(kTestArmDof)};
  const JointMappingResult r = JointMapping::map(arm, J, tau, q, s, qd);
  ASSERT_LT(r.scale, 0.5);
  double worst = 0.0;
  for (int i = 0; i < kTestArmDof; ++i) worst = std::max(worst, std::abs(qd[i]) / arm.joints[i].qd_max);
  EXPECT_NEAR(worst, 1.0, 1e-12);
  const Twist realised = J * qd;
  EXPECT_LT((realised - r.scale * tau).norm(), test::Tol::kExact * tau.norm());
  EXPECT_LT(lateralAtR(realised, ER, a).norm(), test::Tol::kExact * realised.norm());
}

TEST_F(JointMappingTest, PerJointClippingWouldMakeTheShaftSlide) {
  // negative control for the test above: clipping each joint separately breaks the RCM
  JointMappingSettings s;
  s.joint_limit_gain = 0.0;
  const Twist tau = insertionTwist(Eigen::Vector3d(0.8, -0.5, 0.3));
  JointVector qd{JointVector::Zero(kTestArmDof)};
  const JointMappingResult r = JointMapping::map(arm, J, tau, q, s, qd);
  JointVector unscaled = qd / r.scale;
  for (int i = 0; i < kTestArmDof; ++i) {
    unscaled[i] = std::clamp(unscaled[i], -arm.joints[i].qd_max, arm.joints[i].qd_max);
  }
  const Twist realised = J * unscaled;
  EXPECT_GT(lateralAtR(realised, ER, a).norm(), 1e-3 * realised.norm());
}

TEST_F(JointMappingTest, DampedAndFiniteAtASingularConfiguration) {
  JointMappingSettings s;
  const JointVector q0 = JointVector::Zero(kTestArmDof);  // joints 1, 3, 5 (and 7) aligned: singular
  forwardKinematics(arm, q0, kin);
  flangeJacobianFlange(arm, kin, J);
  Twist tau;
  tau << 0.01, 0.02, -0.01, 0.1, 0.0, 0.2;
  JointVector qd{JointVector::Zero(kTestArmDof)};
  const JointMappingResult r = JointMapping::map(arm, J, tau, q0, s, qd);
  EXPECT_LT(r.sigma_min, 1e-6);
  EXPECT_NEAR(r.damping, s.max_damping, 1e-6);
  EXPECT_TRUE(qd.allFinite());
  EXPECT_TRUE(r.finite);
}

TEST_F(JointMappingTest, NonFiniteTwistGivesZero) {
  JointMappingSettings s;
  Twist tau = Twist::Zero();
  tau[3] = NAN;
  JointVector qd = JointVector::Ones(kTestArmDof);
  const JointMappingResult r = JointMapping::map(arm, J, tau, q, s, qd);
  EXPECT_FALSE(r.finite);
  EXPECT_EQ(qd.norm(), 0.0);
}

}  // namespace
}  // namespace rcmsim::control
