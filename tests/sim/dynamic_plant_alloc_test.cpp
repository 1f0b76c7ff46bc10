// Checks that DynamicPlant::step() and its readouts allocate nothing: this binary replaces the
// global operator new with a counting one.
#include <gtest/gtest.h>

#include "mujoco_fixture.hpp"
#include "rcmsim/sim/dynamic_plant.hpp"
#include "rcmsim/sim/world_loader.hpp"
#include "support/counting_new.hpp"

// the shipped Panda has 7 joints
[[maybe_unused]] static constexpr int kTestArmDof = 7;

namespace rcmsim::sim {
namespace {

TEST(DynamicPlantAllocation, StepAndReadoutsDoNotAllocate) {
  // the tool inserted through the trocar (as in dynamic_plant_test), so that contacts occur
  WorldConfig cfg;
  cfg.incision_W =
      Eigen::Vector3d(0.4737, 0.0, 0.5155) + 0.15 * Eigen::Vector3d(0.0998, 0.0, -0.995);
  cfg.tissue_normal_W = Eigen::Vector3d(-0.0998, 0.0, 0.995);
  DynamicPlant p(MjModelShared(test::loadWorldWithPanda(test::worldTemplatePath(), cfg)), 0.002);
  control::JointVector cmd = control::JointVector::Zero(kTestArmDof);
  cmd[0] = 0.05;
  p.step(cmd);  // warm-up outside the counted window

  const long before = ::rcmsim::test::g_allocations.load();
  double sink = 0.0;
  int contacts = 0;
  for (int s = 0; s < 200; ++s) {
    if (p.step(cmd) != StepStatus::kOk) break;
    sink += p.q().sum() + p.qd().sum() + p.X_WF().translation().x() + p.p_WT().x() +
            p.toolAxisWorld().z() + p.trocarDisplacement() + p.trocarContactForce() +
            p.p_WTrocar().y() + (p.stateFinite() ? 1.0 : 0.0);
    contacts += p.trocarContactCount();
  }
  const long during = ::rcmsim::test::g_allocations.load() - before;
  std::printf("  allocations in 200 control periods: %ld (contacts seen %d, checksum %.3g)\n",
              during, contacts, sink);
  EXPECT_EQ(during, 0);
  EXPECT_GT(contacts, 0);  // the contact path was exercised
  // the counter itself works
  const long probe = ::rcmsim::test::g_allocations.load();
  auto* leak_check = new int(3);
  EXPECT_EQ(::rcmsim::test::g_allocations.load(), probe + 1);
  delete leak_check;
}

}  // namespace
}  // namespace rcmsim::sim
