// Simulation::step() and step(qd_cmd) allocate nothing, in the approach and in the insertion,
// on both plants and with every sensing key on: this binary counts global operator new.
#include <gtest/gtest.h>

#include "rcmsim/run/simulation.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"
#include "support/counting_new.hpp"

namespace rcmsim::run {
namespace {

struct Case {
  const char* name;
  const char* scenario;
  std::vector<scenario::ParamOverride> params;
  bool outside;  // step(qd_cmd) instead of step()
};

class SimulationAllocation : public ::testing::TestWithParam<Case> {};

TEST_P(SimulationAllocation, StepsAllocateNothing) {
  const Case& c = GetParam();
  Simulation sim(scenario::loadScenario(std::string(RCMSIM_SCENARIO_DIR) + "/" + c.scenario, c.params),
                 RCMSIM_MODEL_DIR);
  const control::JointVector qd = control::JointVector::Constant(sim.robot().arm.dof, 0.001);
  const auto step = [&] { return c.outside ? (sim.observation(), sim.step(qd)) : sim.step(); };
  long during = 0;
  long steps = 0;
  for (long k = 0; k < 13000 && !sim.done(); ++k) {
    const bool counted = (k >= 10 && k < 2000) || k >= 10000;  // approach, insertion
    const long before = ::rcmsim::test::g_allocations.load();
    const bool recorded = step();
    if (counted) {
      during += ::rcmsim::test::g_allocations.load() - before;
      ++steps;
    }
    ASSERT_TRUE(recorded) << sim.result().abort_reason;
  }
  std::printf("  %s: %ld allocations in %ld counted steps; reached insertion %d\n", c.name,
              during, steps, sim.result().reached_insertion ? 1 : 0);
  EXPECT_GT(steps, 4000);
  EXPECT_EQ(during, 0);
  if (!c.outside) {
    EXPECT_TRUE(sim.result().reached_insertion);
  }
  // the counter itself works
  const long probe = ::rcmsim::test::g_allocations.load();
  auto* p = new int(3);
  EXPECT_EQ(::rcmsim::test::g_allocations.load(), probe + 1);
  delete p;
}

INSTANTIATE_TEST_SUITE_P(
    Run, SimulationAllocation,
    ::testing::Values(
        Case{"dynamic", "default.yaml", {}, false},
        Case{"kinematic", "default.yaml", {{"mode", "kinematic"}}, false},
        Case{"sensing", "breathing.yaml",
             {{"sensing.joint_noise_std", "1e-5"}, {"sensing.trocar_noise_std", "1e-5"},
              {"sensing.joint_filter_cutoff", "50"}, {"sensing.command_delay", "2"},
              {"sensing.trocar_delay", "0.003"}},
             false},
        // a constant command never ends the approach: the stall watchdog is off here
        Case{"outside", "default.yaml", {{"watchdog.approach_stall_time", "0"}}, true}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace rcmsim::run
