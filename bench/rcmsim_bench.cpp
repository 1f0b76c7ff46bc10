// rcmsim_bench: the controller, kinematics, physics and whole-run benchmarks of docs/performance.md.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "rcmsim/control/control_stack.hpp"
#include "rcmsim/control/kinematic_plant.hpp"
#include "rcmsim/control/kinematics.hpp"
#include "rcmsim/description/urdf_loader.hpp"
#include "rcmsim/run/runner.hpp"
#include "rcmsim/scenario/path_points.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"
#include "rcmsim/sim/dynamic_plant.hpp"
#include "rcmsim/sim/implicit_fast_step.hpp"
#include "rcmsim/sim/world_loader.hpp"

// the shipped Panda has 7 joints
[[maybe_unused]] static constexpr int kTestArmDof = 7;

namespace {

using namespace rcmsim;

const std::string kModels = RCMSIM_MODEL_DIR;
const std::string kScenarios = RCMSIM_SCENARIO_DIR;

// a ControlStack on the default scenario, driven kinematically into the insertion phase
struct InsertionState {
  std::unique_ptr<control::ControlStack> stack;
  control::JointVector q{control::JointVector::Zero(kTestArmDof)};
};

InsertionState makeInsertionState(control::NullSpaceMethod method,
                                  control::ControlMethod law = control::ControlMethod::TaskPriority) {
  scenario::Scenario s = scenario::loadScenario(kScenarios + "/default.yaml");
  const run::RobotSetup robot = run::setupRobot(s, kModels);
  const control::ArmModel& arm = robot.arm;
  control::ControllerConfig cfg = run::controllerConfigFor(s, robot);
  cfg.null_space = method;
  cfg.method = law;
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

void controllerStep(benchmark::State& state, control::NullSpaceMethod method,
                    control::ControlMethod law = control::ControlMethod::TaskPriority) {
  InsertionState st = makeInsertionState(method, law);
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

// one step of each control.method (docs/controllers.md); task_priority is BM_ControllerStep_Analytic
void BM_ControllerStep_AugmentedJacobian(benchmark::State& state) {
  controllerStep(state, control::NullSpaceMethod::Analytic, control::ControlMethod::AugmentedJacobian);
}
BENCHMARK(BM_ControllerStep_AugmentedJacobian);

void BM_ControllerStep_Weighted(benchmark::State& state) {
  controllerStep(state, control::NullSpaceMethod::Analytic, control::ControlMethod::Weighted);
}
BENCHMARK(BM_ControllerStep_Weighted);

void BM_Kinematics(benchmark::State& state) {
  const control::ArmModel arm = description::loadArmModelFromUrdf(kModels + "/arm.urdf");
  control::JointVector q{control::JointVector::Zero(kTestArmDof)};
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

scenario::Scenario defaultScenario(scenario::PhysicsIntegrator integrator) {
  scenario::Scenario s = scenario::loadScenario(kScenarios + "/default.yaml");
  s.physics.integrator = integrator;
  return s;
}

sim::Integrator simIntegrator(scenario::PhysicsIntegrator i) {
  return i == scenario::PhysicsIntegrator::kImplicit ? sim::Integrator::kImplicit
                                                     : sim::Integrator::kImplicitFast;
}

// records the joint commands of a run, to replay its physics alone
class CommandRecorder : public run::StepObserver {
 public:
  void onStep(const run::StepSample& sample) override { cmds.push_back(sample.belief.control->qd_cmd); }
  std::vector<control::JointVector> cmds;
};

// The physics steps of a default.yaml run, alone: the commands of a whole run are recorded
// once, then each benchmark iteration is one physics step of the plant on them (servo set-points,
// mj_step1, gravity/Coriolis compensation, the integrator, the state check): the approach, the
// insertion with its trocar contacts, in order, restarting from the initial state after the
// last command. No controller, metrics or logging: this is the floor BM_HeadlessRun is measured
// against ("the bare physics steps of the same run"). control.period = timestep, so one plant
// step is one mj_step.
void physicsStepOfTheRun(benchmark::State& state, scenario::PhysicsIntegrator integrator) {
  const scenario::Scenario s = defaultScenario(integrator);
  CommandRecorder rec;
  run::RunOptions opt;
  opt.observer = &rec;
  run::Runner(s, kModels).run(opt);
  // the last recorded command is never applied by the runner (the run ends after it)
  rec.cmds.pop_back();
  sim::MjModelShared m(run::loadScenarioWorld(kModels + "/world.xml.in", s, run::setupRobot(s, kModels)));
  sim::DynamicPlant plant(m, s.control.period, simIntegrator(integrator), s.physics.contact_substeps);
  if (plant.substeps() != 1) throw std::runtime_error("bench: control.period != timestep");
  plant.reset(s.robot.initial_q);
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == rec.cmds.size()) {
      state.PauseTiming();
      plant.reset(s.robot.initial_q);
      k = 0;
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(plant.step(rec.cmds[k++]));
  }
  state.counters["run_steps"] = static_cast<double>(rec.cmds.size());
}

void BM_PhysicsStep_Bare(benchmark::State& state) {
  physicsStepOfTheRun(state, scenario::PhysicsIntegrator::kImplicitFast);
}
BENCHMARK(BM_PhysicsStep_Bare)->MinTime(2.0);
void BM_PhysicsStep_Bare_MuJoCoImplicit(benchmark::State& state) {
  physicsStepOfTheRun(state, scenario::PhysicsIntegrator::kImplicit);
}
BENCHMARK(BM_PhysicsStep_Bare_MuJoCoImplicit)->MinTime(2.0);

// for the 8 us anchor (mj_step on a capsule arm): the default world stepped from its keyframe
// with zero commands, no compensation and no contacts; the arm sags under gravity, so the state
// is reset to the keyframe every 1000 steps (1 s) outside the timing, before it meets its joint
// limits. Keyframe: mj_step1 + ImplicitFastStep; Keyframe_MuJoCoImplicit: literal mj_step.
void physicsStepKeyframe(benchmark::State& state, bool mujoco_implicit) {
  const scenario::Scenario s = scenario::loadScenario(kScenarios + "/default.yaml");
  sim::MjModelPtr m = run::loadScenarioWorld(kModels + "/world.xml.in", s, run::setupRobot(s, kModels));
  sim::MjDataPtr d(mj_makeData(m.get()));
  sim::ImplicitFastStep fast(m.get());
  int k = 0;
  for (auto _ : state) {
    if (k++ % 1000 == 0) {
      state.PauseTiming();
      mj_resetDataKeyframe(m.get(), d.get(), 0);
      state.ResumeTiming();
    }
    if (mujoco_implicit) {
      mj_step(m.get(), d.get());
    } else {
      mj_step1(m.get(), d.get());
      fast.step2(m.get(), d.get());
    }
  }
}
void BM_PhysicsStep_Keyframe(benchmark::State& state) { physicsStepKeyframe(state, false); }
BENCHMARK(BM_PhysicsStep_Keyframe);
void BM_PhysicsStep_Keyframe_MuJoCoImplicit(benchmark::State& state) {
  physicsStepKeyframe(state, true);
}
BENCHMARK(BM_PhysicsStep_Keyframe_MuJoCoImplicit);

// a whole default.yaml run without video or plots (with timeseries.csv and metrics.json when
// csv:1); the counters come from the runner's own timing of its loop
void headlessRunOf(benchmark::State& state, const scenario::Scenario& s) {
  double sim_time = 0.0, wall_time = 0.0, plant_time = 0.0;
  long long steps = 0;
  for (auto _ : state) {
    run::Runner runner(s, kModels);
    run::RunOptions opt;
    opt.out_dir = state.range(0) ? "/tmp" : "";
    const run::RunMetrics m = runner.run(opt);
    sim_time += m.sim_time_s;
    wall_time += m.wall_time_s;
    plant_time += m.plant_wall_time_s;
    steps += m.control_steps;
  }
  // the runner's cost over the physics of the same run, timed inside it (immune to the machine's
  // speed drifting between this benchmark and BM_PhysicsStep_Bare)
  state.counters["loop_over_plant"] = plant_time > 0 ? wall_time / plant_time : 0.0;
  state.counters["realtime_factor"] = wall_time > 0 ? sim_time / wall_time : 0.0;
  state.counters["wall_s_per_sim_s"] = sim_time > 0 ? wall_time / sim_time : 0.0;
  state.counters["us_per_control_step"] = steps > 0 ? 1e6 * wall_time / static_cast<double>(steps) : 0.0;
}
void headlessRun(benchmark::State& state, scenario::PhysicsIntegrator integrator) {
  headlessRunOf(state, defaultScenario(integrator));
}

// one row per shipped arm: the same task (default.yaml's path and trocar) on each arm's own
// scenario, headless without CSV (csv:0), so that the rows compare the arms and nothing else
void headlessArm(benchmark::State& state, const char* file) {
  headlessRunOf(state, scenario::loadScenario(kScenarios + "/" + file));
}
void BM_HeadlessRunArm_Panda(benchmark::State& state) { headlessArm(state, "default.yaml"); }
void BM_HeadlessRunArm_Iiwa14(benchmark::State& state) { headlessArm(state, "iiwa14.yaml"); }
void BM_HeadlessRunArm_Ur5e(benchmark::State& state) { headlessArm(state, "ur5e.yaml"); }
BENCHMARK(BM_HeadlessRunArm_Panda)->Arg(0)->ArgName("csv")->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_HeadlessRunArm_Iiwa14)->Arg(0)->ArgName("csv")->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_HeadlessRunArm_Ur5e)->Arg(0)->ArgName("csv")->Unit(benchmark::kMillisecond)->Iterations(5);
void BM_HeadlessRun(benchmark::State& state) {
  headlessRun(state, scenario::PhysicsIntegrator::kImplicitFast);
}
BENCHMARK(BM_HeadlessRun)
    ->Arg(1)
    ->Arg(0)
    ->ArgName("csv")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
void BM_HeadlessRun_MuJoCoImplicit(benchmark::State& state) {
  headlessRun(state, scenario::PhysicsIntegrator::kImplicit);
}
BENCHMARK(BM_HeadlessRun_MuJoCoImplicit)
    ->Arg(1)
    ->ArgName("csv")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
