#include "rcmsim/control/incision_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace rcmsim::control {
namespace {

TEST(IncisionEstimator, FollowsAConstantVelocityWithoutLag) {
  const double T = 0.001, tau = 0.025;
  IncisionEstimator e(T, tau);
  const Eigen::Vector3d p0(0.5, -0.1, 0.25), v(0.002, -0.004, 0.007);
  e.update(p0);
  EXPECT_EQ(e.position(), p0);
  EXPECT_EQ(e.velocity(), Eigen::Vector3d::Zero());
  for (int k = 1; k <= 2000; ++k) e.update(p0 + v * (k * T));
  // the start's error decays as (1 + t/tau) exp(-t/tau): after 80 tau less than 1e-30 of it
  EXPECT_LT((e.position() - (p0 + v * (2000 * T))).norm(), 1e-13);
  EXPECT_LT((e.velocity() - v).norm(), 1e-11);
}

TEST(IncisionEstimator, LagsAConstantAccelerationByATauSquared) {
  const double T = 0.001, tau = 0.025;
  IncisionEstimator e(T, tau);
  const Eigen::Vector3d A(0.0, 0.0, 0.012);  // m/s^2: 5 mm of breathing at 0.25 Hz at its peak
  for (int k = 0; k <= 4000; ++k) {
    const double t = k * T;
    e.update(0.5 * A * t * t);
  }
  const double t = 4000 * T;
  const double lag = (0.5 * A * t * t - e.position()).norm();
  // the discrete tracker's steady lag is A T^2 (1 - a) / b with a = 2 T/tau, b = (T/tau)^2,
  // i.e. A tau^2 (1 - 2 T / tau)
  EXPECT_NEAR(lag, A.norm() * tau * tau * (1.0 - 2.0 * T / tau), 1e-9);
}

TEST(IncisionEstimator, PassesLessThanAThirdOfTheReadingsNoise) {
  const double T = 0.001, sigma = 2e-5;
  IncisionEstimator e(T, 0.025);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, sigma);
  double sq = 0.0;
  int count = 0;
  for (int k = 0; k < 40000; ++k) {
    e.update(Eigen::Vector3d(n(rng), n(rng), n(rng)));
    if (k > 1000) {
      sq += e.position().squaredNorm();
      count += 3;
    }
  }
  const double ratio = std::sqrt(sq / count) / sigma;
  std::printf("  estimate noise / reading noise = %.3f\n", ratio);
  EXPECT_LT(ratio, 1.0 / 3.0);
  EXPECT_GT(ratio, 0.05);  // it is a filter of the reading, not a constant
}

TEST(IncisionEstimator, ThirdOrderFollowsAConstantAccelerationWithoutLag) {
  const double T = 0.001, tau = 0.025;
  IncisionEstimator e(T, tau, IncisionEstimator::Order::ConstantAcceleration);
  const Eigen::Vector3d p0(0.5, -0.1, 0.25), v(0.002, -0.004, 0.007), A(0.01, 0.0, -0.02);
  const auto at = [&](int k) {
    const double t = k * T;
    return Eigen::Vector3d(p0 + v * t + 0.5 * A * t * t);
  };
  for (int k = 0; k <= 4000; ++k) e.update(at(k));
  // the start's error decays as a polynomial in t/tau times exp(-t/tau): gone after 160 tau
  EXPECT_LT((e.position() - at(4000)).norm(), 1e-12);
  EXPECT_LT((e.velocity() - (v + A * (4000 * T))).norm(), 1e-10);
  EXPECT_LT((e.acceleration() - A).norm(), 1e-8);
  // the second order lags the same motion by about A tau^2 (0.014 mm here)
  IncisionEstimator second(T, tau);
  for (int k = 0; k <= 4000; ++k) second.update(at(k));
  EXPECT_GT((second.position() - at(4000)).norm(), 0.5 * A.norm() * tau * tau);
  EXPECT_EQ(second.acceleration(), Eigen::Vector3d::Zero());
}

TEST(IncisionEstimator, ThirdOrderFollowsBreathingWithinTheCubeOfOmegaTau) {
  // 6 mm at 0.5 Hz, the fastest breathing of the sweeps in docs/disturbances.md
  const double T = 0.001, tau = 0.025, amp = 0.006, w = 2.0 * M_PI * 0.5;
  IncisionEstimator e(T, tau, IncisionEstimator::Order::ConstantAcceleration);
  IncisionEstimator second(T, tau);
  double worst = 0.0, worst2 = 0.0;
  for (int k = 0; k <= 10000; ++k) {
    const double t = k * T;
    const Eigen::Vector3d z(0.0, 0.0, amp * std::sin(w * t));
    e.update(z);
    second.update(z);
    if (t > 2.0) {
      worst = std::max(worst, (e.position() - z).norm());
      worst2 = std::max(worst2, (second.position() - z).norm());
    }
  }
  const double cube = std::pow(w * tau, 3) * amp;  // 2.9 um
  std::printf("  sinusoid error: third order %.3g m, second order %.3g m, (w tau)^3 A = %.3g m\n",
              worst, worst2, cube);
  EXPECT_LT(worst, 1.5 * cube);
  EXPECT_GT(worst, 0.5 * cube);
  EXPECT_GT(worst2, 5.0 * worst);  // the second order lags it by about (w tau)^2 A
}

TEST(IncisionEstimator, RejectsBadTimes) {
  EXPECT_THROW(IncisionEstimator(0.001, 0.003, IncisionEstimator::Order::ConstantAcceleration),
               std::invalid_argument);
  EXPECT_NO_THROW(IncisionEstimator(0.001, 0.004, IncisionEstimator::Order::ConstantAcceleration));
  EXPECT_THROW(IncisionEstimator(0.0, 0.05), std::invalid_argument);
  EXPECT_THROW(IncisionEstimator(0.001, 0.0015), std::invalid_argument);
  EXPECT_THROW(IncisionEstimator(0.001, std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace rcmsim::control
