// run::Simulation, stepped by hand: the same run as the Runner, belief and truth kept apart,
// outside commands scored like the built-in controller's, and its contract (errors, seeds).
#include "rcmsim/run/simulation.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "rcmsim/control/control_stack.hpp"
#include "rcmsim/run/runner.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"
#include "simulation_support.hpp"

namespace rcmsim::run {
namespace {

scenario::Scenario load(const std::string& name, const std::vector<scenario::ParamOverride>& params = {}) {
  return scenario::loadScenario(std::string(RCMSIM_SCENARIO_DIR) + "/" + name, params);
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Simulation, SteppedByHandItIsTheRunnersRun) {
  const scenario::Scenario s = load("default.yaml");
  const auto dir = std::filesystem::temp_directory_path() /
                   ("rcmsim_simulation_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.max_sim_time = 11.0;  // into the insertion
  const RunMetrics by_runner = Runner(s, RCMSIM_MODEL_DIR).run(opt);
  const std::string file = readFile((dir / "timeseries.csv").string());
  std::filesystem::remove_all(dir);

  Simulation sim(s, RCMSIM_MODEL_DIR);
  sim.setMaxSimTime(11.0);
  const test::Episode e = test::runEpisode(sim);
  EXPECT_TRUE(by_runner.reached_insertion);
  EXPECT_EQ(e.metrics, test::metricsWithoutWallTimes(by_runner));
  EXPECT_EQ(TimeseriesWriter::header(7) + "\n" + e.csv, file);
  EXPECT_DOUBLE_EQ(sim.time(), 11.0);
  EXPECT_THROW(sim.step(), std::logic_error);  // done: reset() first
}

TEST(Simulation, BeliefIsWhatTheControllerSawTruthIsTheWorld) {
  // breathing.yaml: the incision moves and the controller tracks it (incision_estimate:
  // measured); the controller's RCM error is to its estimate, the truth's to the real point
  const scenario::Scenario s =
      load("breathing.yaml", {{"sensing.trocar_noise_std", "2e-5"}, {"sensing.trocar_delay", "0.005"}});
  Simulation sim(s, RCMSIM_MODEL_DIR);
  sim.setMaxSimTime(14.0);
  int apart = 0, steps = 0;
  double largest_gap = 0.0;
  while (!sim.done()) {
    ASSERT_TRUE(sim.step());
    const StepSample& x = sim.sample();
    ++steps;
    const control::ControlStepResult& c = *x.belief.control;
    // the estimate the controller targets, and its error against the true point
    EXPECT_EQ(x.belief.p_WR, sim.controller().incisionPoint());
    EXPECT_EQ(x.truth.incision_estimate_error_m, (x.belief.p_WR - x.truth.p_WR).norm());
    if (c.rcm_error_m != x.truth.rcm_error_m) ++apart;
    largest_gap = std::max(largest_gap, (x.belief.p_WR - x.truth.p_WR).norm());
  }
  EXPECT_EQ(apart, steps);  // never the same number
  EXPECT_GT(largest_gap, 1e-5);
  EXPECT_LT(largest_gap, 5e-3);
}

TEST(Simulation, TheCsvRowHoldsTheTruthAndTheControllersOwnView) {
  // breathing.yaml: the truth columns are the world's, the belief_* columns the controller's
  Simulation sim(load("breathing.yaml"), RCMSIM_MODEL_DIR);
  sim.setMaxSimTime(13.0);
  int differ = 0;
  while (!sim.done()) {
    ASSERT_TRUE(sim.step());
    const StepSample& x = sim.sample();
    TimeseriesRow row;
    fillTimeseriesRow(x, row);
    EXPECT_EQ(row.rcm_error_m, x.truth.rcm_error_m);
    EXPECT_EQ(row.p_WT, x.truth.p_WT);
    EXPECT_EQ(row.belief_rcm_error_m, x.belief.control->rcm_error_m);
    EXPECT_EQ(row.belief_p_WR, x.belief.p_WR);
    EXPECT_EQ(row.qd_cmd_rad_s, x.belief.control->qd_cmd);
    if (row.rcm_error_m != row.belief_rcm_error_m) ++differ;
    if (x.phase() == control::Phase::Approach) {
      EXPECT_TRUE(std::isnan(row.belief_path_error_m));
    } else {
      EXPECT_EQ(row.belief_path_error_m, x.belief.control->path_error_m);
    }
  }
  EXPECT_GT(differ, 1000);
}

TEST(Simulation, WithoutDisturbancesTheBeliefIsTheTruth) {
  Simulation sim(load("default.yaml"), RCMSIM_MODEL_DIR);
  sim.setMaxSimTime(10.5);
  while (!sim.done()) {
    ASSERT_TRUE(sim.step());
    const StepSample& x = sim.sample();
    EXPECT_EQ(x.truth.rcm_error_m, x.belief.control->rcm_error_m);
    EXPECT_EQ(x.truth.p_WT, x.belief.control->p_WT);
    EXPECT_EQ(*x.truth.q, *x.belief.q);
    EXPECT_EQ(x.truth.incision_estimate_error_m, 0.0);
  }
}

TEST(Simulation, TheSeedIsTheNoisesAndOnlyTheNoises) {
  const scenario::Scenario s = load("default.yaml", {{"sensing.joint_noise_std", "1e-5"}});
  Simulation sim(s, RCMSIM_MODEL_DIR);
  sim.setMaxSimTime(10.3);
  const test::Episode a = test::runEpisode(sim);
  sim.reset(s.seed);
  const test::Episode b = test::runEpisode(sim);
  sim.reset(s.seed + 1);
  const test::Episode c = test::runEpisode(sim);
  EXPECT_TRUE(a.csv == b.csv);
  EXPECT_EQ(a.metrics, b.metrics);
  EXPECT_FALSE(a.csv == c.csv);
  EXPECT_EQ(c.m.seed, s.seed + 1);
}

// steps `sim` with outside commands that a second, shipped controller computes from each
// observation: what a Python controller does
test::Episode runOutside(Simulation& sim, control::Controller& mine) {
  test::Episode e;
  control::ControlStepResult out;
  while (!sim.done()) {
    const Observation& obs = sim.observation();
    if (sim.done()) break;
    if (obs.servo_lag) mine.setServoLag(*obs.servo_lag);
    mine.step(*obs.q, out);
    if (sim.step(out.qd_cmd)) test::appendRow(sim, e.csv);
  }
  e.m = sim.result();
  e.metrics = test::metricsWithoutWallTimes(e.m);
  return e;
}

TEST(Simulation, AnOutsideCommandIsScoredLikeTheBuiltInControllers) {
  // the shipped controller's commands given from outside: the same run, metric for metric,
  // in both limit modes (the safety net leaves an admissible command as it is)
  for (const char* limits : {"enforce", "report"}) {
    SCOPED_TRACE(limits);
    const scenario::Scenario s = load("default.yaml", {{"control.limits", limits}});
    Simulation inside(s, RCMSIM_MODEL_DIR);
    inside.setMaxSimTime(12.0);
    const test::Episode a = test::runEpisode(inside);
    Simulation outside(s, RCMSIM_MODEL_DIR);
    outside.setMaxSimTime(12.0);
    const control::ControlStack& shipped = dynamic_cast<const control::ControlStack&>(inside.controller());
    control::ControlStack mine(shipped.arm(), shipped.tool(), shipped.path(),
                               shipped.nominalIncisionPoint(), shipped.config());
    const test::Episode b = runOutside(outside, mine);
    EXPECT_EQ(b.m.controller, "external");
    EXPECT_EQ(b.m.control_steps, a.m.control_steps);
    EXPECT_TRUE(b.m.reached_insertion);
    EXPECT_EQ(b.m.approach_duration_s, a.m.approach_duration_s);
    EXPECT_EQ(b.m.rcm_error_m.max(), a.m.rcm_error_m.max());
    EXPECT_EQ(b.m.rcm_error_m.rms(), a.m.rcm_error_m.rms());
    EXPECT_EQ(b.m.path_error_m.max(), a.m.path_error_m.max());
    EXPECT_EQ(b.m.trocar_force_n.max(), a.m.trocar_force_n.max());
    EXPECT_EQ(b.m.max_jerk_ratio, a.m.max_jerk_ratio);
    EXPECT_EQ(b.m.limited_steps, 0);
  }
}

TEST(Simulation, AnOutsideCommandPassesTheScenariosCommandLimits) {
  // 1 rad/s on every joint from rest: enforce brings it within the limits (the safety net
  // counts its steps), report passes it on and the ratios say how far over it is
  for (const char* limits : {"enforce", "report"}) {
    SCOPED_TRACE(limits);
    Simulation sim(load("default.yaml", {{"control.limits", limits}}), RCMSIM_MODEL_DIR);
    sim.setMaxSimTime(0.2);
    const control::JointVector qd = control::JointVector::Constant(7, 1.0);
    while (!sim.done()) sim.step(qd);
    const RunMetrics m = sim.result();
    if (std::string(limits) == "enforce") {
      EXPECT_GT(m.limited_steps, 10);
      EXPECT_TRUE(m.admissible());
      EXPECT_LE(m.max_jerk_ratio, 1.0 + 1e-9);
    } else {
      EXPECT_EQ(m.limited_steps, 0);
      EXPECT_GT(m.max_acceleration_ratio, 10.0);
    }
  }
}

TEST(Simulation, ANonFiniteOutsideCommandEndsTheRunBeforeThePlantSeesIt) {
  Simulation sim(load("default.yaml"), RCMSIM_MODEL_DIR);
  control::JointVector qd = control::JointVector::Zero(7);
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(sim.step(qd));
  qd[2] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(sim.step(qd));
  EXPECT_TRUE(sim.done());
  const RunMetrics m = sim.result();
  EXPECT_EQ(m.abort_reason, "controller external: non-finite command at t = 0.050 s");
  EXPECT_FALSE(m.completed);
  EXPECT_EQ(sim.sample().k, 49);  // the last sample is the last admitted step
}

TEST(Simulation, ItsContractIsCheckedWithClearErrors) {
  Simulation sim(load("default.yaml"), RCMSIM_MODEL_DIR);
  EXPECT_FALSE(sim.hasSample());
  EXPECT_THROW(sim.step(control::JointVector::Zero(6)), std::invalid_argument);
  ASSERT_TRUE(sim.step());
  EXPECT_THROW(sim.step(control::JointVector::Zero(7)), std::logic_error);  // not in one episode
  sim.reset();
  ASSERT_TRUE(sim.step(control::JointVector::Zero(7)));
  EXPECT_THROW(sim.step(), std::logic_error);
  sim.abort("closed");
  EXPECT_TRUE(sim.done());
  EXPECT_EQ(sim.result().abort_reason, "closed");
  EXPECT_THROW(sim.observation(), std::logic_error);
  sim.reset();
  EXPECT_FALSE(sim.done());
  EXPECT_EQ(sim.result().abort_reason, "");
  // a negative seed is refused, and the episode is the one before it
  ASSERT_TRUE(sim.step());
  EXPECT_THROW(sim.reset(-1), std::invalid_argument);
  EXPECT_EQ(sim.sample().k, 0);
  ASSERT_TRUE(sim.step());
  EXPECT_EQ(sim.sample().k, 1);
}

TEST(Simulation, AWatchdogTripIsFollowedByAControlledStopOfRecordedSteps) {
  Simulation sim(load("default.yaml", {{"watchdog.rcm_error_limit", "5e-7"}}), RCMSIM_MODEL_DIR);
  long long stop_samples = 0;
  double last_speed = 1.0;
  while (!sim.done()) {
    if (!sim.step()) break;
    if (sim.sample().stopping) {
      ++stop_samples;
      last_speed = sim.sample().belief.control->qd_cmd.norm();
    }
  }
  const RunMetrics m = sim.result();
  EXPECT_FALSE(m.completed);
  EXPECT_EQ(m.abort_reason.rfind("watchdog: RCM error", 0), 0u) << m.abort_reason;
  EXPECT_GT(stop_samples, 0);
  EXPECT_EQ(stop_samples, m.stop_steps);
  EXPECT_EQ(last_speed, 0.0);
  EXPECT_TRUE(m.admissible());
}

}  // namespace
}  // namespace rcmsim::run

namespace rcmsim::run {
namespace {

// the rows a run logs, kept in memory (what the Python API's timeseries holds)
class KeptRows final : public TimeseriesSink {
 public:
  void onRow(const TimeseriesRow& row) override {
    std::array<double, 64> v{};
    const int n = TimeseriesWriter::rowValues(row, v.data());
    rows.emplace_back(v.begin(), v.begin() + n);
  }
  std::vector<std::vector<double>> rows;
};

// commands from outside: the shipped controller's, until a given step, where it throws
class ShippedUntil final : public CommandSource {
 public:
  ShippedUntil(const control::ControlStack& shipped, long long fail_at)
      : mine_(shipped.arm(), shipped.tool(), shipped.path(), shipped.nominalIncisionPoint(),
              shipped.config()),
        fail_at_(fail_at) {}
  const control::JointVector& command(const Observation& o) override {
    if (o.k == fail_at_) throw std::runtime_error("lost the arm");
    if (o.servo_lag) mine_.setServoLag(*o.servo_lag);
    mine_.step(*o.q, out_);
    return out_.qd_cmd;
  }

 private:
  control::ControlStack mine_;
  control::ControlStepResult out_;
  long long fail_at_;
};

TEST(Runner, ACommandSourceIsScoredLikeTheControllerAndItsRowsAreTheCsvs) {
  const scenario::Scenario s = load("default.yaml", {{"output.log_every", "7"}});
  const std::string dir = ::testing::TempDir() + "/runner_command_source";
  std::filesystem::create_directories(dir);
  RunMetrics inside;
  {
    Runner r(s, RCMSIM_MODEL_DIR);
    RunOptions opt;
    opt.max_sim_time = 12.0;
    inside = r.run(opt);
  }
  Runner r(s, RCMSIM_MODEL_DIR);
  ShippedUntil source(dynamic_cast<const control::ControlStack&>(r.controller()), -1);
  KeptRows rows;
  RunOptions opt;
  opt.max_sim_time = 12.0;
  opt.out_dir = dir;
  opt.rows = &rows;
  opt.command = &source;
  const RunMetrics m = r.run(opt);
  EXPECT_EQ(m.controller, "external");
  EXPECT_EQ(m.control_steps, inside.control_steps);
  EXPECT_EQ(m.rcm_error_m.max(), inside.rcm_error_m.max());
  EXPECT_EQ(m.path_error_m.rms(), inside.path_error_m.rms());
  // every 7th step, and each row is the CSV's line, field for field
  std::ifstream csv(dir + "/timeseries.csv");
  std::string line;
  std::getline(csv, line);
  std::size_t i = 0;
  while (std::getline(csv, line)) {
    ASSERT_LT(i, rows.rows.size());
    std::stringstream fields(line);
    std::string f;
    std::size_t j = 0;
    while (std::getline(fields, f, ',')) {
      const double v = rows.rows[i][j++];
      if (f.empty()) {
        EXPECT_TRUE(std::isnan(v));
      } else {
        EXPECT_EQ(std::stod(f), v) << "row " << i << " field " << j;
      }
    }
    // a last field left empty (a NaN: no patient's clearance) ends the line with its comma
    if (!line.empty() && line.back() == ',' && j < rows.rows[i].size()) {
      EXPECT_TRUE(std::isnan(rows.rows[i][j++]));
    }
    EXPECT_EQ(j, rows.rows[i].size());
    ++i;
  }
  EXPECT_EQ(i, rows.rows.size());
  EXPECT_EQ(static_cast<long long>(i), (m.control_steps + 6) / 7);
}

TEST(Runner, ACommandSourceThatThrowsEndsTheRunThereWithItsReason) {
  Runner r(load("default.yaml"), RCMSIM_MODEL_DIR);
  ShippedUntil source(dynamic_cast<const control::ControlStack&>(r.controller()), 30);
  RunOptions opt;
  opt.command = &source;
  const RunMetrics m = r.run(opt);
  EXPECT_FALSE(m.completed);
  EXPECT_EQ(m.abort_reason, "controller failed: lost the arm");
  EXPECT_EQ(r.simulation().sample().k, 29);  // the last step it commanded
}

}  // namespace
}  // namespace rcmsim::run

namespace rcmsim::run {
namespace {

TEST(Simulation, AnInsertionOfNoStepLastsExactlyZero) {
  // a 2e-9 m path: the path's end is reached in the step the insertion starts; the difference
  // of the two times rounded to +-1e-15 s before ("-0.000 s")
  scenario::Scenario s = scenario::loadScenarioFromString(
      "name: tiny\nmode: kinematic\npath:\n  points: [[0, 0, 0], [0, 0, -2e-9]]\n", "tiny.yaml");
  Simulation sim(s, RCMSIM_MODEL_DIR);
  while (!sim.done()) sim.step();
  const RunMetrics m = sim.result();
  ASSERT_TRUE(m.reached_insertion);
  EXPECT_EQ(m.insertion_duration_s, 0.0);
  EXPECT_FALSE(std::signbit(m.insertion_duration_s));
}


// Runner::start/advance/finish is run() in steps (what the viewer's frame loop drives): the
// same bytes
TEST(Simulation, TheRunnersStepsAreItsRun) {
  const scenario::Scenario s = load("default.yaml");
  const auto dir = std::filesystem::temp_directory_path() / ("rcmsim_runner_steps_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "a");
  std::filesystem::create_directories(dir / "b");
  RunOptions opt;
  opt.max_sim_time = 2.0;
  opt.out_dir = (dir / "a").string();
  const RunMetrics whole = Runner(s, RCMSIM_MODEL_DIR).run(opt);
  opt.out_dir = (dir / "b").string();
  Runner stepped(s, RCMSIM_MODEL_DIR);
  stepped.start(opt);
  long long steps = 0;
  while (stepped.advance()) ++steps;
  EXPECT_FALSE(stepped.advance());  // over stays over
  const RunMetrics parts = stepped.finish();
  EXPECT_EQ(steps + 1, parts.control_steps);  // the last step returns false
  EXPECT_EQ(test::metricsWithoutWallTimes(whole), test::metricsWithoutWallTimes(parts));
  const std::string a = readFile((dir / "a/timeseries.csv").string());
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, readFile((dir / "b/timeseries.csv").string()));
  EXPECT_THROW(stepped.start(opt), std::logic_error);  // one run per Runner

  // finish() before the end aborts the run there, with its CSV complete to that step
  Runner cut(s, RCMSIM_MODEL_DIR);
  opt.out_dir = (dir / "b").string();
  cut.start(opt);
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(cut.advance());
  const RunMetrics early = cut.finish();
  EXPECT_FALSE(early.completed);
  EXPECT_EQ(early.abort_reason, "stopped before its end");
  EXPECT_EQ(early.control_steps, 100);
  const std::string b = readFile((dir / "b/timeseries.csv").string());
  EXPECT_EQ(std::count(b.begin(), b.end(), '\n'), 101);  // header + 100 rows
  EXPECT_EQ(b, a.substr(0, b.size()));
  std::filesystem::remove_all(dir);
}

// a push from outside (the viewer's ctrl+drag): applied to the body, recorded in each sample,
// counted in the metrics, and gone after reset()
TEST(Simulation, APushMovesTheArmIsRecordedAndCounted) {
  const scenario::Scenario s = load("default.yaml");
  Simulation ref(s, RCMSIM_MODEL_DIR);
  Simulation sim(s, RCMSIM_MODEL_DIR);
  const int body = mj_name2id(sim.worldModel().get(), mjOBJ_BODY, "link4");
  ASSERT_GT(body, 0);
  const double period = s.control.period;
  Eigen::Matrix<double, 6, 1> down = Eigen::Matrix<double, 6, 1>::Zero();
  down[2] = -40.0;  // N, world -z
  double z_ref = 0.0, z_pushed = 0.0;
  for (int k = 0; k < 1200; ++k) {
    if (k == 300) sim.setPerturbation(body, down);
    if (k == 500) sim.clearPerturbation();
    if (k == 800) sim.setPerturbation(body, -down);
    if (k == 850) sim.clearPerturbation();
    ASSERT_TRUE(ref.step());
    ASSERT_TRUE(sim.step());
    const double f = sim.sample().truth.perturbation_n;
    // a push set before step k acts over the period that ends at step k (the plant's move
    // to t_k)
    const bool on = (k >= 300 && k < 500) || (k >= 800 && k < 850);
    EXPECT_DOUBLE_EQ(f, on ? 40.0 : 0.0) << k;
    if (k == 500) {
      z_ref = ref.sample().truth.p_WT.z();
      z_pushed = sim.sample().truth.p_WT.z();
    }
    if (k < 300) {
      EXPECT_EQ(sim.sample().truth.p_WT, ref.sample().truth.p_WT) << k;
    }
  }
  // pushed down, the tool went down against the servos
  EXPECT_LT(z_pushed, z_ref - 1e-5) << "ref " << z_ref << " pushed " << z_pushed;
  const RunMetrics m = sim.result();
  EXPECT_EQ(m.perturbations, 2);
  EXPECT_NEAR(m.perturbation_time_s, 250 * period, 1e-9);
  EXPECT_EQ(ref.result().perturbations, 0);
  EXPECT_NE(metricsToJson(m).find("\"perturbation\": {\n    \"count\": 2,"), std::string::npos) << metricsToJson(m);
  // after reset: no push, the reference run to the bit
  sim.reset();
  ref.reset();
  for (int k = 0; k < 400; ++k) {
    ASSERT_TRUE(ref.step());
    ASSERT_TRUE(sim.step());
    ASSERT_EQ(sim.sample().truth.p_WT, ref.sample().truth.p_WT) << k;
    ASSERT_EQ(sim.sample().truth.perturbation_n, 0.0);
  }
}

TEST(Simulation, APushNeedsTheMuJoCoWorldAndAValidBodyAndWrench) {
  Simulation kin(load("default.yaml", {{"mode", "kinematic"}}), RCMSIM_MODEL_DIR);
  Eigen::Matrix<double, 6, 1> f = Eigen::Matrix<double, 6, 1>::Zero();
  f[0] = 1.0;
  try {
    kin.setPerturbation(1, f);
    ADD_FAILURE() << "a push on the kinematic plant was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mode: dynamic"), std::string::npos) << e.what();
  }
  Simulation dyn(load("default.yaml"), RCMSIM_MODEL_DIR);
  const int nbody = dyn.worldModel()->nbody;
  EXPECT_THROW(dyn.setPerturbation(0, f), std::invalid_argument);      // the world body
  EXPECT_THROW(dyn.setPerturbation(nbody, f), std::invalid_argument);  // past the last
  f[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(dyn.setPerturbation(2, f), std::invalid_argument);
  dyn.clearPerturbation();  // nothing to clear: fine
  ASSERT_TRUE(dyn.step());
  EXPECT_EQ(dyn.sample().truth.perturbation_n, 0.0);
  // the trocar's joints are recorded in dynamic mode, NaN in kinematic mode
  for (double v : dyn.sample().truth.trocar_q) EXPECT_TRUE(std::isfinite(v));
  ASSERT_TRUE(kin.step());
  for (double v : kin.sample().truth.trocar_q) EXPECT_TRUE(std::isnan(v));
}
}  // namespace
}  // namespace rcmsim::run
