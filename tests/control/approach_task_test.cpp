#include "rcmsim/control/approach_task.hpp"

#include <gtest/gtest.h>

#include "control_test_support.hpp"

namespace rcmsim::control {
namespace {

TEST(ApproachTask, TipMovesAtGainTimesTR) {
  auto rng = test::seededRng(201);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Vector3d TR = test::randomVector(rng, 0.1);
    const Eigen::Vector3d ET = test::randomVector(rng, 0.3);
    const Twist tau = ApproachTask::twist(TR, 0.3);
    const Eigen::Vector3d v_T = tau.head<3>() + tau.tail<3>().cross(ET);  // tip velocity
    EXPECT_LT((v_T - 0.3 * TR).norm(), 1e-15);
  }
}

}  // namespace
}  // namespace rcmsim::control
