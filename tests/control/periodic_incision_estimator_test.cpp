#include "rcmsim/control/periodic_incision_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "rcmsim/control/incision_estimator.hpp"

namespace rcmsim::control {
namespace {

using Estimator = PeriodicIncisionEstimator;

// p(t): a drift at constant velocity plus a breath of rate f (Hz) along `amplitude`
struct Motion {
  Eigen::Vector3d p0{0.4, -0.05, 0.1};
  Eigen::Vector3d v{0.0004, -0.0002, 0.0001};
  Eigen::Vector3d amplitude{0.001, -0.002, 0.005};
  double f{0.3};
  double phase{0.7};
  Eigen::Vector3d at(double t) const {
    return p0 + v * t + amplitude * std::sin(2.0 * M_PI * f * t + phase);
  }
  Eigen::Vector3d velocityAt(double t) const {
    return v + amplitude * (2.0 * M_PI * f * std::cos(2.0 * M_PI * f * t + phase));
  }
};

TEST(PeriodicIncisionEstimator, PlacesEverySixPolesOfItsErrorAtExpMinusTOverTau) {
  // the error moves with A = (I - L H) F; its characteristic polynomial is (z - lambda)^6 when
  // trace(A^k) = 6 lambda^k for k = 1..6 (Newton's identities), a check that does not need
  // the (ill-conditioned) eigenvalues of a sixfold pole
  for (const double tau : {0.3, 0.6, 1.2}) {
    for (const double f : {0.1, 0.25, 0.5, 2.0}) {
      const double T = 0.001;
      const Estimator e(T, tau, f);
      Eigen::Matrix<double, 1, Estimator::kStates> h =
          Eigen::Matrix<double, 1, Estimator::kStates>::Zero();
      h(0) = 1.0;
      h(2) = 1.0;
      const Estimator::Transition a =
          (Estimator::Transition::Identity() - e.gain() * h) * e.transition();
      const double lambda = std::exp(-T / tau);
      Estimator::Transition ak = Estimator::Transition::Identity();
      for (int k = 1; k <= 6; ++k) {
        ak = ak * a;
        EXPECT_NEAR(ak.trace(), 6.0 * std::pow(lambda, k), 1e-9)
            << "tau " << tau << " f " << f << " k " << k;
      }
    }
  }
}

TEST(PeriodicIncisionEstimator, FollowsABreathAndADriftWithoutSteadyLag) {
  const double T = 0.001;
  const Motion m;
  Estimator e(T, 0.6, m.f);
  double worst = 0.0, worst_v = 0.0;
  for (int k = 0; k <= 40000; ++k) {
    const double t = k * T;
    e.update(m.at(t));
    if (t > 30.0) {
      worst = std::max(worst, (e.position() - m.at(t)).norm());
      worst_v = std::max(worst_v, (e.velocity() - m.velocityAt(t)).norm());
    }
  }
  EXPECT_LT(worst, 1e-9);    // m, of a 5.5 mm breath
  EXPECT_LT(worst_v, 1e-8);  // m/s
  EXPECT_DOUBLE_EQ(e.timeConstant(), 0.6);
}

TEST(PeriodicIncisionEstimator, APolynomialTrackerOfTheSameNoiseLagsTheBreath) {
  // the reason for the breath model: at an equal averaging time the third-order tracker lags a
  // 0.5 Hz breath by about (w tau)^3 of it
  const double T = 0.001, tau = 0.6;
  Motion m;
  m.f = 0.5;
  Estimator e(T, tau, m.f);
  IncisionEstimator poly(T, tau, IncisionEstimator::Order::ConstantAcceleration);
  double worst = 0.0, worst_poly = 0.0;
  for (int k = 0; k <= 40000; ++k) {
    const double t = k * T;
    e.update(m.at(t));
    poly.update(m.at(t));
    if (t > 30.0) {
      worst = std::max(worst, (e.position() - m.at(t)).norm());
      worst_poly = std::max(worst_poly, (poly.position() - m.at(t)).norm());
    }
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(worst_poly, 1e-3);  // m: more than a millimetre of a 5.5 mm breath
}

TEST(PeriodicIncisionEstimator, ARateOffByDwLeavesAboutTheSquareOfDwTau) {
  const double T = 0.001, tau = 0.6;
  for (const double off : {0.01, 0.02, 0.05}) {
    Motion m;
    m.f = 0.5;
    Estimator e(T, tau, m.f / (1.0 + off));  // the ventilator's rate, off by `off`
    double worst = 0.0;
    for (int k = 0; k <= 60000; ++k) {
      const double t = k * T;
      e.update(m.at(t));
      if (t > 40.0) worst = std::max(worst, (e.position() - m.at(t)).norm());
    }
    const double dw_tau = 2.0 * M_PI * (m.f - m.f / (1.0 + off)) * tau;
    const double bound = dw_tau * dw_tau * m.amplitude.norm();
    std::printf("  rate off %.0f %%: error %.3g um, (dw tau)^2 A = %.3g um\n", 100.0 * off,
                1e6 * worst, 1e6 * bound);
    EXPECT_LT(worst, 3.0 * bound);
    EXPECT_GT(worst, 0.1 * bound);  // the model is of the rate given, not of the true one
  }
}

TEST(PeriodicIncisionEstimator, AveragesTheReadingsNoiseBetterThanTheFastTracker) {
  const double T = 0.001, sigma = 2e-5;
  const Motion m;
  Estimator e(T, 0.6, m.f);
  IncisionEstimator fast(T, 0.025, IncisionEstimator::Order::ConstantAcceleration);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, sigma);
  double sq = 0.0, sq_fast = 0.0, sq_v = 0.0;
  int count = 0;
  for (int k = 0; k <= 60000; ++k) {
    const double t = k * T;
    const Eigen::Vector3d z = m.at(t) + Eigen::Vector3d(n(rng), n(rng), n(rng));
    e.update(z);
    fast.update(z);
    if (t > 10.0) {
      sq += (e.position() - m.at(t)).squaredNorm();
      sq_fast += (fast.position() - m.at(t)).squaredNorm();
      sq_v += (e.velocity() - m.velocityAt(t)).squaredNorm();
      count += 3;
    }
  }
  const double ratio = std::sqrt(sq / count) / sigma;
  const double ratio_fast = std::sqrt(sq_fast / count) / sigma;
  std::printf("  estimate noise / reading noise: breath model %.3f, 25 ms tracker %.3f; "
              "velocity noise %.3g m/s\n",
              ratio, ratio_fast, std::sqrt(sq_v / count));
  EXPECT_LT(ratio, 0.12);
  EXPECT_GT(ratio, 0.01);  // a filter of the reading, not a constant
  EXPECT_LT(ratio, 0.5 * ratio_fast);
  EXPECT_LT(std::sqrt(sq_v / count), 2e-5);  // m/s
}

TEST(PeriodicIncisionEstimator, WarmsUpFromAShortTimeConstantToTau) {
  const double T = 0.001;
  Estimator e(T, 1.2, 0.25);
  EXPECT_DOUBLE_EQ(e.timeConstant(), Estimator::kWarmupStart);
  // an unknown 5 mm breath from the first reading: learnt within 8 x 0.3 s, not 8 x 1.2 s
  Motion m;
  m.f = 0.25;
  m.v.setZero();
  double err_at_3s = 0.0;
  for (int k = 0; k <= 3000; ++k) {
    e.update(m.at(k * T));
    err_at_3s = (e.position() - m.at(k * T)).norm();
  }
  EXPECT_LT(e.timeConstant(), 1.2);
  EXPECT_LT(err_at_3s, 2e-4);
  for (int k = 3001; k <= 20000; ++k) e.update(m.at(k * T));
  EXPECT_DOUBLE_EQ(e.timeConstant(), 1.2);
  e.reset();
  EXPECT_DOUBLE_EQ(e.timeConstant(), Estimator::kWarmupStart);
  EXPECT_EQ(e.position(), Eigen::Vector3d::Zero());
  // shorter than the warm-up's start: a single stage
  EXPECT_DOUBLE_EQ(Estimator(T, 0.1, 0.25).timeConstant(), 0.1);
}

TEST(PeriodicIncisionEstimator, TakesTheFirstReadingAsItIs) {
  Estimator e(0.001, 0.6, 0.25);
  const Eigen::Vector3d z(0.3, 0.2, -0.1);
  e.update(z);
  EXPECT_EQ(e.position(), z);
  EXPECT_EQ(e.velocity(), Eigen::Vector3d::Zero());
  EXPECT_EQ(e.breath(), Eigen::Vector3d::Zero());
}

TEST(PeriodicIncisionEstimator, RefusesWhatItCannotModel) {
  EXPECT_THROW(Estimator(0.0, 0.6, 0.25), std::invalid_argument);
  EXPECT_THROW(Estimator(0.001, 0.003, 0.25), std::invalid_argument);  // < 4 periods
  EXPECT_THROW(Estimator(0.001, 0.6, 0.0), std::invalid_argument);
  EXPECT_THROW(Estimator(0.001, 0.6, 250.0), std::invalid_argument);  // a quarter of 1 kHz
  EXPECT_THROW(Estimator(0.001, std::nan(""), 0.25), std::invalid_argument);
  EXPECT_NO_THROW(Estimator(0.001, 0.004, 0.25));
}

}  // namespace
}  // namespace rcmsim::control
