// The arm's clearance to the patient and the table: measured in both modes, kept by the task in
// the redundancy, and a part inside the patient or table ends the run naming it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rcmsim/run/runner.hpp"
#include "rcmsim/run/simulation.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"

namespace rcmsim::run {
namespace {

RunMetrics runScenario(const std::string& file, const std::vector<scenario::ParamOverride>& params) {
  const scenario::Scenario s = scenario::loadScenario(RCMSIM_SCENARIO_DIR "/" + file, params);
  Simulation sim(s, RCMSIM_MODEL_DIR);
  while (!sim.done()) sim.step();
  return sim.result();
}

scenario::ParamOverride param(const std::string& key, const std::string& value) {
  return scenario::ParamOverride{key, value};
}

TEST(Clearance, TheTaskKeepsTheWristAwayWithoutTouchingTheRcmOrThePath) {
  const RunMetrics off = runScenario("abdomen_close.yaml", {param("control.clearance.gain", "0")});
  const RunMetrics on = runScenario("abdomen_close.yaml", {});
  ASSERT_TRUE(off.completed && on.completed) << off.abort_reason << on.abort_reason;
  // without the task link7 comes to 33.5 mm; with it the nearest is the flange at 38.6 mm (on
  // the tool axis: no redundancy moves it)
  EXPECT_EQ(off.clearance.link, "link7");
  EXPECT_LT(off.clearance.min_m, 0.034);
  EXPECT_GT(on.clearance.min_m, 0.038);
  // link7's own minimum rises to the flange's, which nothing but the placement moves
  const auto part = [](const RunMetrics& m, const std::string& name) {
    for (const auto& p : m.clearance.parts) {
      if (p.name == name) return p.min_m;
    }
    return std::numeric_limits<double>::quiet_NaN();
  };
  EXPECT_LT(part(off, "link7"), 0.034);
  EXPECT_GT(part(on, "link7"), 0.0385);
  EXPECT_NEAR(part(on, "flange"), part(off, "flange"), 1e-4);
  EXPECT_EQ(on.clearance.parts.size(), 10u);  // link0..7, flange, tool
  EXPECT_EQ(on.clearance.body, "abdomen");
  // the RCM and the path as without it, to a tenth of a micrometre, and the net idle
  EXPECT_NEAR(on.rcm_error_m.max(), off.rcm_error_m.max(), 1e-7);
  EXPECT_NEAR(on.path_error_m.rms(), off.path_error_m.rms(), 1e-7);
  EXPECT_TRUE(on.admissible());
  EXPECT_EQ(on.limited_steps, 0);
  EXPECT_TRUE(on.expect_failures.empty());
  EXPECT_FALSE(off.expect_failures.empty());  // its clearance_min fails without the task
}

TEST(Clearance, AKinematicRunMeasuresItToo) {
  const RunMetrics k = runScenario("abdomen.yaml", {param("mode", "kinematic")});
  ASSERT_TRUE(k.clearance.measured);
  EXPECT_TRUE(std::isfinite(k.clearance.min_m));
  EXPECT_GT(k.clearance.min_m, 0.02);
  EXPECT_FALSE(k.clearance.link.empty());
}

TEST(Clearance, ALinkInsideTheTableAbortsTheRunNamingIt) {
  // the table raised into the arm's base: link0 is inside it from the first step
  const RunMetrics m =
      runScenario("abdomen.yaml", {param("patient.pose.xyz", "[0.3, 0, 0.13]"), param("patient.table.offset", "[-0.3, 0.3]"),
                                   param("patient.table.size", "[0.6, 1.9, 0.13]")});
  EXPECT_FALSE(m.completed);
  EXPECT_NE(m.abort_reason.find("clearance: link 'link0' is inside the table"), std::string::npos) << m.abort_reason;
  EXPECT_LT(m.clearance.min_m, 0.0);
}

TEST(Clearance, AWristDrivenIntoTheAbdomenMidRunAbortsTheRunNamingIt) {
  // a wider, taller abdomen under abdomen_close's tilted port: link7 reaches its surface during
  // the insertion
  const RunMetrics m = runScenario("abdomen_close.yaml", {param("patient.abdomen.size", "[0.16, 0.3, 0.16]"),
                                                          param("robot.initial_q", "auto"),
                                                          param("control.clearance.gain", "0")});
  EXPECT_FALSE(m.completed);
  EXPECT_NE(m.abort_reason.find("clearance: link 'link7' is inside the abdomen"), std::string::npos)
      << m.abort_reason;
  EXPECT_GT(m.clearance.t_s, 15.0);  // well into the insertion, not at the start
  EXPECT_TRUE(m.reached_insertion);
  EXPECT_TRUE(m.admissible());  // the controlled stop within the limits
}

TEST(Clearance, WithoutAPatientNothingIsMeasured) {
  const RunMetrics m = runScenario("default.yaml", {param("duration", "1")});
  EXPECT_FALSE(m.clearance.measured);
}

}  // namespace
}  // namespace rcmsim::run
