#include "rcmsim/run/drift_series.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace rcmsim::run {
namespace {

// the exact figures of a stored series, computed here independently
struct Exact {
  double slope, ratio;
};
Exact exact(const std::vector<double>& e, double dt) {
  const std::size_t n = e.size();
  double st = 0, se = 0, stt = 0, ste = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    st += t;
    se += e[i];
    stt += t * t;
    ste += t * e[i];
  }
  const double N = static_cast<double>(n);
  const std::size_t w = n / 10;
  double a = 0, b = 0;
  for (std::size_t i = 0; i < w; ++i) a += e[i] * e[i];
  for (std::size_t i = n - w; i < n; ++i) b += e[i] * e[i];
  return {(N * ste - st * se) / (N * stt - st * st), std::sqrt(b / a)};
}

TEST(DriftSeries, ALinearDriftGivesItsSlopeAndRatio) {
  // e = 1e-6 + 2e-7 t over 10 s at 1 ms: slope 2e-7 m/s
  const double dt = 0.001;
  DriftSeries d(dt);
  std::vector<double> e;
  for (int i = 0; i < 10000; ++i) {
    e.push_back(1e-6 + 2e-7 * i * dt);
    d.add(e.back());
  }
  const Drift r = d.drift();
  const Exact x = exact(e, dt);
  EXPECT_NEAR(r.slope, 2e-7, 1e-18);
  ASSERT_TRUE(r.has_ratio);
  EXPECT_NEAR(r.end_over_start, x.ratio, 1e-12);
  EXPECT_GT(r.end_over_start, 2.5);  // about (1e-6 + 1.9e-6) / (1e-6 + 0.1e-6)
  EXPECT_DOUBLE_EQ(r.window_s, 1.0);
  EXPECT_EQ(r.samples, 10000);
}

TEST(DriftSeries, AFlatSeriesHasNoDrift) {
  DriftSeries d(0.001);
  for (int i = 0; i < 5000; ++i) d.add(3e-6);
  const Drift r = d.drift();
  EXPECT_NEAR(r.slope, 0.0, 1e-18);
  ASSERT_TRUE(r.has_ratio);
  EXPECT_NEAR(r.end_over_start, 1.0, 1e-12);
}

TEST(DriftSeries, LongSeriesKeepTheirWindowsToABlock) {
  // 200 000 noisy samples: blocks are merged five times; the ratio stays within 0.5 %
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1e-7);
  const double dt = 0.001;
  DriftSeries d(dt);
  std::vector<double> e;
  for (int i = 0; i < 200000; ++i) {
    e.push_back(1e-6 + 1e-8 * i * dt + noise(rng));
    d.add(e.back());
  }
  const Drift r = d.drift();
  const Exact x = exact(e, dt);
  std::printf("slope %.6g (exact %.6g), ratio %.6g (exact %.6g), window %.3f s\n", r.slope, x.slope,
              r.end_over_start, x.ratio, r.window_s);
  EXPECT_NEAR(r.slope, x.slope, 1e-9 * std::abs(x.slope) + 1e-20);
  EXPECT_NEAR(r.end_over_start, x.ratio, 0.005 * x.ratio);
  EXPECT_NEAR(r.window_s, 20.0, 0.1);
}

TEST(DriftSeries, TooFewSamplesOrAZeroStartGiveNoRatio) {
  DriftSeries d(0.01);
  for (int i = 0; i < 9; ++i) d.add(1e-6 * i);
  EXPECT_FALSE(d.drift().has_ratio);
  DriftSeries z(0.01);
  for (int i = 0; i < 100; ++i) z.add(i < 50 ? 0.0 : 1e-6);
  EXPECT_FALSE(z.drift().has_ratio);  // the first tenth is all zero: no ratio, not infinity
  DriftSeries nan(0.01);
  nan.add(std::nan(""));
  EXPECT_EQ(nan.drift().samples, 0);
  EXPECT_THROW(DriftSeries(0.0), std::invalid_argument);
}

}  // namespace
}  // namespace rcmsim::run
