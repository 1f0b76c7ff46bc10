// One full control step (FK, alignment, phase logic, path step, joint mapping) and one plant
// step allocate nothing: global operator new is replaced in this test binary to count calls.
#include <gtest/gtest.h>

#include "closed_loop_support.hpp"
#include "support/counting_new.hpp"

namespace rcmsim::control {
namespace {

class AllocationTest
    : public ::testing::TestWithParam<std::tuple<NullSpaceMethod, PlantMode, LimitMode, ControlMethod>> {};

TEST_P(AllocationTest, StepsAllocateNothingInAnyPhase) {
  const ArmModel arm = test::loadArm();
  const ToolModel tool = test::defaultTool();
  const Eigen::Vector3d p_WR = test::defaultIncision();
  ControllerConfig cfg;
  cfg.null_space = std::get<0>(GetParam());
  cfg.limit_mode = std::get<2>(GetParam());  // Enforce: speed scaling, corner plan, safety net
  cfg.method = std::get<3>(GetParam());      // every shipped insertion law
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  ASSERT_TRUE(test::approachDryRun(arm, tool, p_WR, cfg, PlantMode::Pose, test::defaultQ(), 0.1, a_W));
  ControlStack stack(arm, tool, Path(test::replicationPathPoints(p_WR, a_W)), p_WR, cfg);
  KinematicPlant plant(arm, std::get<1>(GetParam()));
  plant.reset(test::defaultQ());
  ControlStepResult out;
  int phases_seen[3] = {0, 0, 0};
  int steps = 0;
  const long before = ::rcmsim::test::g_allocations.load();
  for (; steps < 3000; ++steps) {
    stack.step(plant.q(), out);
    ++phases_seen[static_cast<int>(out.phase)];
    if (out.phase == Phase::Done && phases_seen[2] > 5) break;
    plant.step(out.qd_cmd, out.twist_E, 0.1);
  }
  const long after = ::rcmsim::test::g_allocations.load();
  std::printf("%d steps (approach %d, insertion %d, done %d): %ld allocations\n", steps, phases_seen[0],
              phases_seen[1], phases_seen[2], after - before);
  EXPECT_EQ(after - before, 0);
  EXPECT_GT(phases_seen[0], 0);
  EXPECT_GT(phases_seen[1], 0);
  EXPECT_GT(phases_seen[2], 0);
}

TEST(AllocationCounter, CountsAllocations) {
  // the counter works: a vector allocation is seen
  const long before = ::rcmsim::test::g_allocations.load();
  std::vector<double>* v = new std::vector<double>(100, 1.0);
  const long after = ::rcmsim::test::g_allocations.load();
  delete v;
  EXPECT_GE(after - before, 2);
}

INSTANTIATE_TEST_SUITE_P(Variants, AllocationTest,
                         ::testing::Combine(::testing::Values(NullSpaceMethod::Analytic, NullSpaceMethod::Svd),
                                            ::testing::Values(PlantMode::Joint, PlantMode::Pose),
                                            ::testing::Values(LimitMode::Report, LimitMode::Enforce),
                                            ::testing::Values(ControlMethod::TaskPriority,
                                                              ControlMethod::AugmentedJacobian,
                                                              ControlMethod::Weighted)));

}  // namespace
}  // namespace rcmsim::control
