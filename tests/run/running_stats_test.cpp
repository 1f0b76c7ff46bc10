#include "rcmsim/run/running_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace rcmsim::run {
namespace {

TEST(RunningStats, EmptyIsZero) {
  RunningStats s;
  EXPECT_EQ(s.count(), 0);
  EXPECT_EQ(s.mean(), 0.0);
  EXPECT_EQ(s.stddev(), 0.0);
  EXPECT_EQ(s.rms(), 0.0);
  EXPECT_EQ(s.max(), 0.0);
}

TEST(RunningStats, MatchesTwoPassFormulasOnRandomData) {
  const unsigned seed = 4242;
  SCOPED_TRACE(seed);
  std::mt19937 rng(seed);
  std::normal_distribution<double> dist(3e-5, 1e-5);
  std::vector<double> x(10000);
  RunningStats s;
  for (double& v : x) {
    v = dist(rng);
    s.add(v);
  }
  // two-pass reference
  double sum = 0, sum_sq = 0, mx = -1e300;
  for (double v : x) {
    sum += v;
    sum_sq += v * v;
    mx = std::max(mx, v);
  }
  const double mean = sum / x.size();
  double var = 0;
  for (double v : x) var += (v - mean) * (v - mean);
  var /= x.size();
  EXPECT_NEAR(s.mean(), mean, 1e-18);
  EXPECT_NEAR(s.stddev(), std::sqrt(var), 1e-17);
  EXPECT_NEAR(s.rms(), std::sqrt(sum_sq / x.size()), 1e-18);
  EXPECT_EQ(s.max(), mx);
  EXPECT_EQ(s.count(), 10000);
}

TEST(RunningStats, NonFiniteSamplesAreCountedNotUsed) {
  RunningStats s;
  s.add(1.0);
  s.add(std::numeric_limits<double>::quiet_NaN());
  s.add(std::numeric_limits<double>::infinity());
  s.add(3.0);
  EXPECT_EQ(s.count(), 2);
  EXPECT_EQ(s.nonFiniteCount(), 2);
  EXPECT_DOUBLE_EQ(s.mean(), 2.0);
  EXPECT_DOUBLE_EQ(s.max(), 3.0);
  EXPECT_DOUBLE_EQ(s.stddev(), 1.0);
}

TEST(RunningStats, NegativeOnlySamplesHaveNegativeMax) {
  RunningStats s;
  s.add(-2.0);
  s.add(-1.0);
  EXPECT_EQ(s.max(), -1.0);
}

}  // namespace
}  // namespace rcmsim::run
