#include "rcmsim/control/rcm_metrics.hpp"

#include <gtest/gtest.h>

namespace rcmsim::control {
namespace {

TEST(RcmMetrics, DistanceToShaftLine) {
  // axis along z through the tip (1, 2, 3); R offset 0.003 m in x and anywhere along z
  const Eigen::Vector3d p_WT(1.0, 2.0, 3.0);
  EXPECT_NEAR(rcmError({1.003, 2.0, 7.0}, p_WT, {0, 0, 1}), 0.003, 1e-15);
  EXPECT_NEAR(rcmError({1.003, 2.0, -7.0}, p_WT, {0, 0, -2}), 0.003, 1e-15);  // non-unit axis
  // 3-4-5 triangle: R at (3, 4, 0) from the tip, axis x: distance 4
  EXPECT_NEAR(rcmError({4.0, 6.0, 3.0}, p_WT, {1, 0, 0}), 4.0, 1e-14);
}

TEST(RcmMetrics, ZeroAxisFallsBackToPointDistance) {
  EXPECT_NEAR(rcmError({3.0, 4.0, 0.0}, {0, 0, 0}, {0, 0, 0}), 5.0, 1e-15);
}

}  // namespace
}  // namespace rcmsim::control
