// Reset is a reset: on every shipped scenario, an episode run, reset and run again gives the
// same CSV rows and metrics to the bit (label "scenario": the whole scenarios, Release only).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "rcmsim/scenario/scenario_loader.hpp"
#include "simulation_support.hpp"

namespace rcmsim::run {
namespace {

std::vector<std::string> shippedScenarios() {
  std::vector<std::string> names;
  for (const auto& f : std::filesystem::directory_iterator(RCMSIM_SCENARIO_DIR)) {
    if (f.path().extension() == ".yaml") names.push_back(f.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

class ResetIsAReset : public ::testing::TestWithParam<std::string> {};

TEST_P(ResetIsAReset, RunResetRunGivesTheSameEpisodeToTheBit) {
  const scenario::Scenario s =
      scenario::loadScenario(std::string(RCMSIM_SCENARIO_DIR) + "/" + GetParam() + ".yaml");
  Simulation sim(s, RCMSIM_MODEL_DIR);
  const test::Episode first = test::runEpisode(sim);
  ASSERT_GT(first.m.control_steps, 100);
  sim.reset();
  const test::Episode second = test::runEpisode(sim);
  EXPECT_EQ(second.m.control_steps, first.m.control_steps);
  EXPECT_EQ(second.metrics, first.metrics);
  EXPECT_TRUE(second.csv == first.csv) << "the CSV rows differ";
  // and both are the run a fresh simulation gives
  Simulation fresh(s, RCMSIM_MODEL_DIR);
  const test::Episode third = test::runEpisode(fresh);
  EXPECT_EQ(third.metrics, first.metrics);
  EXPECT_TRUE(third.csv == first.csv) << "the CSV rows differ from a fresh simulation's";
}

INSTANTIATE_TEST_SUITE_P(Shipped, ResetIsAReset, ::testing::ValuesIn(shippedScenarios()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace rcmsim::run
