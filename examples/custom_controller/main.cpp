// A user's controller, written outside the rcmsim tree against the installed package, run through
// rcmsim's own runner on a shipped scenario (docs/controllers.md, "Your own controller").
//
// The law here is the paper's task-priority law with a gain schedule: the RCM correction is
// doubled at the pivot and fades back to the paper's gain over the first 5 mm of depth, where a
// lateral error matters most. Everything else (approach, phases, path follower, command limits,
// joint mapping, metrics) is rcmsim's.
//
// usage: custom_controller [SCENARIO.yaml] [OUT_DIR]   (default: the installed default.yaml)
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include "rcmsim/control/control_stack.hpp"
#include "rcmsim/control/task_priority_law.hpp"
#include "rcmsim/run/runner.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"

namespace {

// An InsertionLaw gives the flange twist tau = tau_f + T_W v_t for the tip velocity v_t that the
// path asks for. It must stay linear in v_t (the command limits scale that part) and must not
// allocate in compute().
class GainScheduledLaw final : public rcmsim::control::InsertionLaw {
 public:
  const char* name() const override { return "gain_scheduled"; }
  void reset() override { paper_.reset(); }
  void start(const rcmsim::control::InsertionGeometry& g) override { paper_.start(g); }
  void compute(const rcmsim::control::InsertionGeometry& g,
               rcmsim::control::InsertionLawOutput& out) override {
    paper_.compute(g, out);
    const double depth_m = g.tip_to_incision_m;
    out.tau_f *= 1.0 + std::exp(-depth_m / kFadeDepth_m);  // 2x at the pivot, 1x deep inside
    ++calls_;
  }
  long long calls() const { return calls_; }

 private:
  static constexpr double kFadeDepth_m = 0.005;
  rcmsim::control::TaskPriorityLaw paper_;
  long long calls_{0};
};

}  // namespace

int main(int argc, char** argv) {
  const std::string scenario_path =
      argc > 1 ? argv[1] : std::string(RCMSIM_INSTALLED_SCENARIO_DIR) + "/default.yaml";
  const std::string out_dir = argc > 2 ? argv[2] : "";
  try {
    const rcmsim::scenario::Scenario s = rcmsim::scenario::loadScenario(scenario_path);
    const GainScheduledLaw* law = nullptr;
    // the runner asks for a controller; ControlStack takes our law instead of control.method's
    rcmsim::run::ControllerFactory factory = [&law](const rcmsim::run::ControllerContext& c) {
      auto mine = std::make_unique<GainScheduledLaw>();
      law = mine.get();
      return std::make_unique<rcmsim::control::ControlStack>(c.arm, c.tool, c.path, c.p_WR,
                                                             c.config, std::move(mine));
    };
    rcmsim::run::Runner runner(s, RCMSIM_INSTALLED_MODEL_DIR, nullptr, factory);
    rcmsim::run::RunOptions options;
    options.out_dir = out_dir;  // empty: no files, metrics only
    const rcmsim::run::RunMetrics m = runner.run(options);
    std::fputs(rcmsim::run::metricsSummary(m).c_str(), stdout);
    std::printf("controller %s: %lld law steps\n", m.controller.c_str(), law ? law->calls() : 0LL);
    if (!m.completed) {
      std::fprintf(stderr, "custom_controller: run aborted: %s\n", m.abort_reason.c_str());
      return 3;
    }
    return m.controller == "gain_scheduled" && law && law->calls() > 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "custom_controller: %s\n", e.what());
    return 2;
  }
}
