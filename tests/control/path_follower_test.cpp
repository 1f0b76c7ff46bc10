#include "rcmsim/control/path_follower.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "control_test_support.hpp"

namespace rcmsim::control {
namespace {

constexpr double kBeta = -10.0;     // 1/s
constexpr double kVTissue = 0.003;  // m/s

TEST(PathFollower, SpeedIsVTissueNearThePath) {
  const Path path({{0, 0, 0}, {0.05, 0, 0}});
  PathFollower f(path);
  for (int trial = 0; trial < 20; ++trial) {
    // |d| up to 0.25 mm: beta |d| < v_tissue
    const Eigen::Vector3d p(0.01 + 0.001 * trial, 0.00025 * std::cos(trial), 0.00025 * std::sin(trial));
    f.reset();
    PathFollowerOutput out;
    f.step(p, kBeta, kVTissue, 1e-4, 16, 0.005, out);
    EXPECT_NEAR(out.v_t_W.norm(), kVTissue, 1e-15);
    EXPECT_NEAR(out.alpha, std::sqrt(kVTissue * kVTissue - std::pow(kBeta * out.projection.distance, 2)), 1e-15);
    EXPECT_GT(out.v_t_W.x(), 0.0);  // advances along K_s
  }
}

TEST(PathFollower, FarFromThePathOnlyReturns) {
  const Path path({{0, 0, 0}, {0.05, 0, 0}});
  PathFollower f(path);
  PathFollowerOutput out;
  f.step({0.01, 0.001, 0}, kBeta, kVTissue, 1e-4, 16, 0.005, out);  // beta |d| = 10 mm/s > 3
  EXPECT_EQ(out.alpha, 0.0);
  EXPECT_LT((out.v_t_W - Eigen::Vector3d(0, -0.01, 0)).norm(), 1e-15);
}

// Erratum 4: eq (35) as printed, alpha = sqrt((beta|d|)^2 + v^2), makes the tip faster than
// v_tissue near the path (and contradicts Algorithm 2's guard, which sets alpha = 0 when far)
TEST(PathFollowerErratum, PrintedEq35ExceedsVTissue) {
  const double d = 0.0002;  // m
  const double alpha_printed = std::sqrt(std::pow(kBeta * d, 2) + kVTissue * kVTissue);
  const double speed_printed = std::hypot(alpha_printed, kBeta * d);
  const double speed = std::hypot(pathFollowingAlpha(kBeta, d, kVTissue), kBeta * d);
  EXPECT_GT(speed_printed, 1.1 * kVTissue);
  EXPECT_NEAR(speed, kVTissue, 1e-15);
  // the code, not the printed formula: near the path alpha is below v_tissue (printed: above),
  // and far from it Algorithm 2's guard gives 0 (printed: larger than v_tissue)
  EXPECT_LT(pathFollowingAlpha(kBeta, d, kVTissue), kVTissue);
  EXPECT_GT(alpha_printed, kVTissue);
  const double d_far = 2.0 * kVTissue / std::abs(kBeta);
  EXPECT_EQ(pathFollowingAlpha(kBeta, d_far, kVTissue), 0.0);
  EXPECT_GT(std::sqrt(std::pow(kBeta * d_far, 2) + kVTissue * kVTissue), kVTissue);
}

// a path of three 90-degree corners, each leg resampled every 1 mm
Path cornerPath() {
  const Eigen::Vector3d c[] = {{0, 0, 0}, {0.02, 0, 0}, {0.02, 0.02, 0}, {0.02, 0.02, 0.02}, {0, 0.02, 0.02}};
  std::vector<Eigen::Vector3d> pts{c[0]};
  for (int leg = 0; leg < 4; ++leg) {
    for (int i = 1; i <= 20; ++i) pts.push_back(c[leg] + (c[leg + 1] - c[leg]) * (i / 20.0));
  }
  return Path(pts);
}

TEST(PathFollower, PointMassFollowsSharpCornersToTheEnd) {
  const Path path = cornerPath();
  PathFollower f(path);
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  const double dt = 0.1;
  int steps = 0, segment_changes = 0, stalled = 0, max_stalled = 0;
  double last_progress = 0.0, max_error = 0.0;
  std::size_t last_segment = 0;
  PathFollowerOutput out;
  while (steps < 1000) {
    f.step(p, kBeta, kVTissue, 1e-4, 16, 0.005, out);
    if (out.at_end) break;
    ASSERT_TRUE(out.v_t_W.allFinite());
    ASSERT_GE(out.progress, last_progress);
    ASSERT_GE(out.projection.segment, last_segment);
    if (out.projection.segment != last_segment) ++segment_changes;
    stalled = (out.progress > last_progress) ? 0 : stalled + 1;
    max_stalled = std::max(max_stalled, stalled);
    last_progress = out.progress;
    last_segment = out.projection.segment;
    max_error = std::max(max_error, out.projection.distance);
    p += out.v_t_W * dt;
    ++steps;
  }
  std::cout << "corner path: " << steps << " steps, " << segment_changes << " segment changes, max |d| "
            << max_error * 1e3 << " mm, longest pause " << max_stalled << " steps\n";
  EXPECT_TRUE(out.at_end);
  EXPECT_NEAR(out.progress, 1.0, 1e-12);
  EXPECT_LT(steps, 0.08 / (kVTissue * dt) + 10);  // 80 mm at 0.3 mm per step, a few corner steps
  EXPECT_EQ(segment_changes, static_cast<int>(path.segmentCount()) - 1);  // each segment once
  EXPECT_LE(max_stalled, 2);
  EXPECT_LE(max_error, kVTissue * dt + 1e-12);  // at most one step's overshoot at a corner
}

TEST(PathFollower, PeekDoesNotAdvance) {
  const Path path = cornerPath();
  PathFollower f(path);
  PathProjection pr;
  f.peek({0.02, 0.01, 0}, 64, 0.005, pr);
  EXPECT_GT(pr.segment, 0u);
  EXPECT_EQ(f.cursor().segment, 0u);
}

}  // namespace
}  // namespace rcmsim::control
