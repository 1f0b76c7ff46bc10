// rcmsim_bench: the controller, kinematics, physics and whole-run benchmarks of docs/performance.md.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "rcmsim/control/control_stack.hpp"
#include "rcmsim/control/kinematic_plant.hpp"
#include "rcmsim/control/kinematics.hpp"
#include "rcmsim/description/urdf_loader.hpp"
#include "rcmsim/run/runner.hpp"
#include "rcmsim/scenario/path_points.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"
#include "rcmsim/sim/world_loader.hpp"

namespace {

using namespace rcmsim;

const std::string kModels = RCMSIM_MODEL_DIR;
const std::string kScenarios = RCMSIM_SCENARIO_DIR;

// a ControlStack on the default scenario, driven kinematically into the insertion phase
struct InsertionState {
  std::unique_ptr<control::ControlStack> stack;
  control::JointVector q;
};

InsertionState makeInsertionState(control::NullSpaceMethod method) {
  scenario::Scenario s = scenario::loadScenario(kScenarios + "/default.yaml");
  const control::ArmModel arm = description::loadArmModelFromUrdf(kModels + "/arm.urdf");
  control::ControllerConfig cfg = run::controllerConfigFor(s);
  cfg.null_space = method;
  InsertionState st;
  st.stack = std::make_unique<control::ControlStack>(arm, s.toolModel(),
                                                     control::Path(scenario::pathPointsWorld(s)),
                                                     s.trocar.position, cfg);
  control::KinematicPlant plant(arm, control::PlantMode::Joint);
  plant.reset(s.robot.initial_q);
  control::ControlStepResult res;
  // run until a few millimetres into the insertion
  for (int k = 0; k < 200000; ++k) {
    st.stack->step(plant.q(), res);
    if (res.phase == control::Phase::Insertion && res.path_progress > 0.1) break;
    plant.step(res.qd_cmd, res.twist_E, s.control.period);
  }
  if (res.phase != control::Phase::Insertion) throw std::runtime_error("bench: no insertion state reached");
  st.q = plant.q();
  return st;
}

void controllerStep(benchmark::State& state, control::NullSpaceMethod method) {
  InsertionState st = makeInsertionState(method);
  control::ControlStepResult res;
  for (auto _ : state) {
    st.stack->step(st.q, res);
    benchmark::DoNotOptimize(res.qd_cmd.data());
    benchmark::ClobberMemory();
  }
}

void BM_ControllerStep_Analytic(benchmark::State& state) {
  controllerStep(state, control::NullSpaceMethod::Analytic);
}
BENCHMARK(BM_ControllerStep_Analytic);

void BM_ControllerStep_SVD(benchmark::State& state) { controllerStep(state, control::NullSpaceMethod::Svd); }
BENCHMARK(BM_ControllerStep_SVD);

void BM_Kinematics(benchmark::State& state) {
  const control::ArmModel arm = description::loadArmModelFromUrdf(kModels + "/arm.urdf");
  control::JointVector q;
  q << 0.1, -0.3, 0.2, -2.2, 0.1, 2.0, 0.8;
  control::KinematicsData data;
  control::ArmJacobian J_E;
  for (auto _ : state) {
    control::forwardKinematics(arm, q, data);
    control::flangeJacobianFlange(arm, data, J_E);
    benchmark::DoNotOptimize(J_E.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Kinematics);

void BM_PhysicsStep_Bare(benchmark::State& state) {
  const scenario::Scenario s = scenario::loadScenario(kScenarios + "/default.yaml");
  sim::MjModelPtr m = sim::loadWorld(kModels + "/world.xml.in", run::worldConfigFor(s));
  sim::MjDataPtr d(mj_makeData(m.get()));
  if (m->nkey > 0) mj_resetDataKeyframe(m.get(), d.get(), 0);
  for (auto _ : state) {
    mj_step(m.get(), d.get());
  }
}
BENCHMARK(BM_PhysicsStep_Bare);

void BM_HeadlessRun(benchmark::State& state) {
  const scenario::Scenario s = scenario::loadScenario(kScenarios + "/default.yaml");
  double sim_time = 0.0, wall_time = 0.0;
  long long steps = 0;
  for (auto _ : state) {
    run::Runner runner(s, kModels);
    run::RunOptions opt;
    opt.out_dir = state.range(0) ? "/tmp" : "";
    const run::RunMetrics m = runner.run(opt);
    sim_time += m.sim_time_s;
    wall_time += m.wall_time_s;
    steps += m.control_steps;
  }
  state.counters["realtime_factor"] = wall_time > 0 ? sim_time / wall_time : 0.0;
  state.counters["wall_s_per_sim_s"] = sim_time > 0 ? wall_time / sim_time : 0.0;
  state.counters["us_per_control_step"] = steps > 0 ? 1e6 * wall_time / static_cast<double>(steps) : 0.0;
}
BENCHMARK(BM_HeadlessRun)->Arg(1)->ArgName("csv")->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
