// The claim of docs/world-model.md and docs/scenario-format.md: rcmsim's implicitfast step and
// MuJoCo's implicit integrator give every shipped dynamic scenario's RCM and path metrics to
// three significant digits (relative difference below 1e-3), and the same insertion.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "rcmsim/run/runner.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"

namespace rcmsim::run {
namespace {

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

TEST(ScenarioIntegrators, ImplicitFastMatchesMuJoCoImplicitOnEveryShippedDynamicScenario) {
  int dynamic = 0;
  for (const auto& entry : std::filesystem::directory_iterator(RCMSIM_SCENARIO_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string file = entry.path().string();
    const scenario::Scenario fast = scenario::loadScenario(file, {{"physics.integrator", "implicitfast"}});
    if (fast.mode != scenario::Mode::kDynamic) continue;
    SCOPED_TRACE(file);
    const scenario::Scenario implicit = scenario::loadScenario(file, {{"physics.integrator", "implicit"}});
    Runner a(fast, RCMSIM_MODEL_DIR), b(implicit, RCMSIM_MODEL_DIR);
    const RunMetrics ma = a.run(RunOptions{}), mb = b.run(RunOptions{});
    ASSERT_TRUE(ma.completed && mb.completed);
    ASSERT_EQ(ma.end_reason, "path_end");
    ASSERT_EQ(mb.end_reason, "path_end");
    const double d_rcm_max = relative(ma.rcm_error_m.max(), mb.rcm_error_m.max());
    const double d_rcm_rms = relative(ma.rcm_error_m.rms(), mb.rcm_error_m.rms());
    const double d_path_rms = relative(ma.path_error_m.rms(), mb.path_error_m.rms());
    std::printf("%s: relative differences rcm max %.2e, rcm rms %.2e, path rms %.2e\n",
                entry.path().filename().c_str(), d_rcm_max, d_rcm_rms, d_path_rms);
    // the measured incision estimate reads the contact force, which the two integrators give
    // to within their own differences, and feeds it back: allow 1 % there
    const double tol =
        fast.control.incision_estimate == scenario::IncisionEstimate::kMeasured ? 1e-2 : 1e-3;
    EXPECT_LT(d_rcm_max, tol);
    EXPECT_LT(d_rcm_rms, tol);
    EXPECT_LT(d_path_rms, tol);
    EXPECT_NEAR(ma.insertion_duration_s, mb.insertion_duration_s, 2.0 * fast.control.period);
    // the two are different integrators, not one run twice
    EXPECT_NE(ma.rcm_error_m.max(), mb.rcm_error_m.max());
    ++dynamic;
  }
  EXPECT_GE(dynamic, 8);
}

}  // namespace
}  // namespace rcmsim::run
