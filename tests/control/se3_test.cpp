#include "rcmsim/control/se3.hpp"

#include <gtest/gtest.h>

#include "control_test_support.hpp"

namespace rcmsim::control {
namespace {

// RK4 of dR/dt = R [w], dp/dt = R v (constant body twist), independent of se3Exp
Eigen::Isometry3d integrateBodyTwist(const Twist& tau, double T, int n) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  const Eigen::Vector3d v = tau.head<3>();
  const Eigen::Vector3d w = tau.tail<3>();
  const Eigen::Matrix3d W = skew(w);
  const double h = T / n;
  for (int i = 0; i < n; ++i) {
    const Eigen::Matrix3d k1 = R * W;
    const Eigen::Vector3d l1 = R * v;
    const Eigen::Matrix3d R2 = R + 0.5 * h * k1;
    const Eigen::Matrix3d k2 = R2 * W;
    const Eigen::Vector3d l2 = R2 * v;
    const Eigen::Matrix3d R3 = R + 0.5 * h * k2;
    const Eigen::Matrix3d k3 = R3 * W;
    const Eigen::Vector3d l3 = R3 * v;
    const Eigen::Matrix3d R4 = R + h * k3;
    const Eigen::Matrix3d k4 = R4 * W;
    const Eigen::Vector3d l4 = R4 * v;
    R += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    p += h / 6.0 * (l1 + 2 * l2 + 2 * l3 + l4);
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

TEST(Se3, SkewIsCrossProduct) {
  auto rng = test::seededRng(11);
  const Eigen::Vector3d x = test::randomVector(rng), y = test::randomVector(rng);
  EXPECT_LT((skew(x) * y - x.cross(y)).norm(), 1e-15);
}

TEST(Se3, ExpMatchesIntegratedConstantTwist) {
  auto rng = test::seededRng(12);
  for (int trial = 0; trial < 20; ++trial) {
    Twist tau;
    tau.head<3>() = test::randomVector(rng, 0.05);
    tau.tail<3>() = test::randomVector(rng, trial < 10 ? 2.0 : 1e-7);  // large and tiny angles
    const double dt = 0.1;
    const Eigen::Isometry3d X = se3Exp(tau, dt);
    const Eigen::Isometry3d Xr = integrateBodyTwist(tau, dt, 400);
    EXPECT_LT((X.matrix() - Xr.matrix()).norm(), 1e-11) << "trial " << trial;
  }
}

TEST(Se3, LogInvertsAngleAxis) {
  auto rng = test::seededRng(13);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d axis = test::randomUnit(rng);
    const double angle = 3.0 * (trial + 0.5) / 20.0;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    EXPECT_LT((so3Log(R) - angle * axis).norm(), 1e-12) << "angle " << angle;
  }
}

}  // namespace
}  // namespace rcmsim::control
