// The clearance task moves the part away only through the redundancy of the RCM and path tasks:
// the flange's self-motion and the tool's roll about its own axis.
#include "rcmsim/control/clearance_task.hpp"

#include <gtest/gtest.h>

#include <random>

#include "rcmsim/control/kinematics.hpp"
#include "rcmsim/description/urdf_loader.hpp"

namespace rcmsim::control {
namespace {

struct Fixture {
  ArmModel arm = description::loadArmModelFromUrdf(RCMSIM_MODEL_DIR "/arm.urdf");
  CommandLimits limits;
  JointVector q = (JointVector(7) << 0.1, -0.3, 0.2, -2.2, 0.1, 2.0, 0.8).finished();
  KinematicsData kin;
  ArmJacobian J_E;
  DampedInverse inv;
  Fixture() {
    limits.velocity = arm.velocityLimits();
    limits.acceleration = (JointVector(7) << 15, 7.5, 10, 12.5, 15, 20, 20).finished();
    limits.jerk = 500.0 * limits.acceleration;
    forwardKinematics(arm, q, kin);
    flangeJacobianFlange(arm, kin, J_E);
    inv.factor(arm, J_E, q, JointMappingSettings{});
  }
  // a point on the body of joint `k` (1-based) with a direction
  ClearanceReading reading(int k, const Eigen::Vector3d& offset_J, const Eigen::Vector3d& n) const {
    ClearanceReading r;
    r.valid = true;
    r.distance_m = 0.02;
    r.moved_by = k;
    r.p_W = kin.X_WJ[k - 1] * offset_J;
    r.n_W = n.normalized();
    return r;
  }
};

TEST(ClearanceTask, ItMovesThePartAwayWithoutMovingTheToolAxis) {
  Fixture f;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d axis_F = Eigen::Vector3d::UnitZ();
  int moved = 0;
  for (int trial = 0; trial < 20; ++trial) {
    ClearanceTask task(f.limits, 0.001);
    const int k = 3 + trial % 5;  // links 3..7
    const ClearanceReading r = f.reading(k, Eigen::Vector3d(0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng)),
                                         Eigen::Vector3d(u(rng), u(rng), u(rng)));
    JointVector qd_c(7);
    const JointVector main = JointVector::Zero(7);
    for (int s = 0; s < 200; ++s) task.step(f.arm, f.kin, f.J_E, f.inv, axis_F, r, 0.05, 2.0, main, qd_c);
    // the flange twist it makes: no linear velocity of the flange origin and a rotation about
    // the tool axis only, so every point of the tool's axis line stays put
    const Twist t = f.J_E * qd_c;
    EXPECT_LT(t.head<3>().norm(), 1e-9 * (1.0 + qd_c.norm())) << trial;
    EXPECT_LT(t.tail<3>().cross(axis_F).norm(), 1e-9 * (1.0 + qd_c.norm())) << trial;
    // the part moves along n (or the redundancy cannot move it at all)
    double along = 0.0;
    for (int i = 0; i < k; ++i) {
      const Eigen::Vector3d z = f.kin.X_WJ[i].linear() * f.arm.joints[i].axis_J;
      along += r.n_W.dot(z.cross(r.p_W - f.kin.X_WJ[i].translation())) * qd_c[i];
    }
    EXPECT_GE(along, -1e-12) << trial;
    if (along > 1e-5) ++moved;
  }
  EXPECT_GE(moved, 10);
}

TEST(ClearanceTask, ItRestsOffTheDistanceWithoutAReadingOrAtGainZero) {
  Fixture f;
  ClearanceTask task(f.limits, 0.001);
  JointVector qd_c(7);
  ClearanceReading r = f.reading(5, Eigen::Vector3d(0.03, 0.0, 0.0), Eigen::Vector3d(0, 1, 1));
  for (double gain : {0.0}) {
    task.step(f.arm, f.kin, f.J_E, f.inv, Eigen::Vector3d::UnitZ(), r, 0.05, gain, JointVector::Zero(7), qd_c);
    EXPECT_TRUE(qd_c.isZero(0.0));
  }
  r.distance_m = 0.06;  // beyond the 0.05 m distance
  task.step(f.arm, f.kin, f.J_E, f.inv, Eigen::Vector3d::UnitZ(), r, 0.05, 2.0, JointVector::Zero(7), qd_c);
  EXPECT_TRUE(qd_c.isZero(0.0));
  r.valid = false;
  r.distance_m = 0.0;
  task.step(f.arm, f.kin, f.J_E, f.inv, Eigen::Vector3d::UnitZ(), r, 0.05, 2.0, JointVector::Zero(7), qd_c);
  EXPECT_TRUE(qd_c.isZero(0.0));
}

TEST(ClearanceTask, ItsTermStaysWithinAQuarterOfTheLimits) {
  // switched on at full shortfall, then off: the term's acceleration and jerk by finite
  // differences stay under a quarter of the arm's limits
  Fixture f;
  const double dt = 0.001;
  ClearanceTask task(f.limits, dt);
  ClearanceReading r = f.reading(6, Eigen::Vector3d(0.0, 0.04, 0.0), Eigen::Vector3d(0.3, -1, 0.2));
  r.distance_m = -0.5;  // far inside the distance: the largest speed it asks
  JointVector qd(7), prev = JointVector::Zero(7), a_prev = JointVector::Zero(7);
  double worst_a = 0.0, worst_j = 0.0, peak = 0.0;
  for (int s = 0; s < 2000; ++s) {
    r.valid = s < 1000;
    task.step(f.arm, f.kin, f.J_E, f.inv, Eigen::Vector3d::UnitZ(), r, 0.05, 10.0, JointVector::Zero(7), qd);
    const JointVector a = (qd - prev) / dt;
    for (int i = 0; i < 7; ++i) {
      worst_a = std::max(worst_a, std::abs(a[i]) / f.limits.acceleration[i]);
      worst_j = std::max(worst_j, std::abs(a[i] - a_prev[i]) / dt / f.limits.jerk[i]);
    }
    peak = std::max(peak, qd.norm());
    prev = qd;
    a_prev = a;
  }
  EXPECT_GT(peak, 1e-3);  // it did move
  EXPECT_LE(worst_a, 0.25);
  EXPECT_LE(worst_j, 0.25);
  EXPECT_LT(prev.norm(), 1e-6);  // and came back to rest
}

}  // namespace
}  // namespace rcmsim::control
