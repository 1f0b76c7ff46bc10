// RCM drift over a long dynamic run: a circle followed eight times round at 15 mm depth, about
// 70 s of simulated insertion with real contact. The RCM error of the last tenth of the
// insertion must not exceed that of the first tenth (beyond a small tolerance): the alignment
// task must hold the pivot, not let it wander as errors accumulate. The tenths are taken over
// the periodic part (path progress past the 19 mm straight entry and radial lead-in, 8.6 % of
// the path): the entry is a different motion, with a lower RCM error, and would make the first
// tenth look better than any later one.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rcmsim/run/runner.hpp"
#include "rcmsim/scenario/scenario_error.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"

namespace rcmsim::run {
namespace {

const char* kLongCircle = R"(
name: drift
mode: dynamic
duration: 120
control:
  period: 0.001
  lambda: 5
  approach_gain: 1.0
  entry_alignment_gain: 1.0
  beta: -5
  v_tissue: 0.003
physics:
  timestep: 0.001
path:
  type: circle
  corner_radius: 0.003
  entry_depth: 0.015
  radius: 0.004
  turns: 8
)";

class RcmCollector : public StepObserver {
 public:
  void onStep(const StepSample& s) override {
    if (s.phase() == control::Phase::Insertion && s.belief.control->path_progress > 0.1) {
      rcm.push_back(s.truth.rcm_error_m);
    }
  }
  std::vector<double> rcm;
};

double rms(const std::vector<double>& v, std::size_t begin, std::size_t end) {
  double sum = 0.0;
  for (std::size_t i = begin; i < end; ++i) sum += v[i] * v[i];
  return std::sqrt(sum / static_cast<double>(end - begin));
}

TEST(RcmDrift, LastTenthOfALongInsertionIsNoWorseThanTheFirst) {
  const scenario::Scenario s = scenario::loadScenarioFromString(kLongCircle, "drift.yaml");
  Runner runner(s, RCMSIM_MODEL_DIR);
  RcmCollector c;
  RunOptions opt;
  opt.observer = &c;
  const RunMetrics m = runner.run(opt);
  ASSERT_TRUE(m.completed) << m.abort_reason;
  ASSERT_EQ(m.end_reason, "path_end");
  ASSERT_GT(m.insertion_duration_s, 60.0) << "the run must be long";
  const std::size_t n = c.rcm.size(), tenth = n / 10;
  const double first = rms(c.rcm, 0, tenth), last = rms(c.rcm, n - tenth, n);
  for (int k = 0; k < 10; ++k) std::printf("tenth %d: %.3g m\n", k, rms(c.rcm, k * tenth, (k + 1) * tenth));
  RecordProperty("rcm_rms_first_tenth_m", std::to_string(first));
  RecordProperty("rcm_rms_last_tenth_m", std::to_string(last));
  std::printf("RCM error RMS: first tenth %.3g m, last tenth %.3g m, max %.3g m over %.1f s\n", first,
              last, m.rcm_error_m.max(), m.insertion_duration_s);
  // measured last/first 0.93; the tenths of this periodic motion differ by up to 12 % from
  // each other, so 10 % growth of the last over the first is the drift band
  EXPECT_LE(last, first * 1.1) << "the RCM drifts";
  EXPECT_LT(m.rcm_error_m.max(), 1e-4);
}

}  // namespace
}  // namespace rcmsim::run

namespace rcmsim::run {
namespace {

// docs/hardening.md: the runner checks the step budget itself, for callers that skip the
// command line's own check (the library, Python)
TEST(RunnerBudget, TheRunnerRefusesARunOverItsStepBudgetBeforeItSteps) {
  const scenario::Scenario s = scenario::loadScenarioFromString(kLongCircle, "drift.yaml");
  Runner runner(s, RCMSIM_MODEL_DIR);
  RunOptions opt;
  opt.max_steps = 1000;
  try {
    (void)runner.run(opt);
    FAIL() << "ran over its step budget";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("over the budget of 1000"), std::string::npos) << e.what();
  }
  EXPECT_EQ(runner.simulation().time(), 0.0);  // not a step was taken
}

}  // namespace
}  // namespace rcmsim::run
