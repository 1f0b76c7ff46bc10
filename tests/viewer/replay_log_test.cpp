// viewer::ReplayLog: a run's timeseries.csv read back with the writer's column list, the state
// between rows interpolated, and a replayed pose equal to the plant's own.
#include "rcmsim/viewer/replay_log.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "rcmsim/app/video_observer.hpp"
#include "rcmsim/run/runner.hpp"
#include "rcmsim/run/timeseries_writer.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"

namespace rcmsim::viewer {
namespace {

namespace fs = std::filesystem;

class ReplayLogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rcmsim_replay_log_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }
  // a 7-joint CSV of n rows at 0.01 s with seeded random joints, written by the writer itself
  std::vector<run::TimeseriesRow> writeRandom(const std::string& name, int n) const {
    std::mt19937 rng(20261218);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<run::TimeseriesRow> rows;
    run::TimeseriesWriter w(path(name), 7);
    for (int i = 0; i < n; ++i) {
      run::TimeseriesRow r;
      r.t_s = 0.01 * i;
      r.phase = i < n / 2 ? 0 : 1;
      r.rcm_error_m = 1e-4 * (1 + u(rng));
      r.path_error_m = i < n / 2 ? std::nan("") : 1e-5;
      r.q_rad = control::JointVector::Zero(7);
      r.qd_cmd_rad_s = control::JointVector::Zero(7);
      for (int j = 0; j < 7; ++j) r.q_rad[j] = u(rng);
      for (int j = 0; j < 7; ++j) r.qd_cmd_rad_s[j] = u(rng);
      for (auto& v : r.trocar_q) v = 1e-3 * u(rng);
      r.limited = i % 3 == 0;
      r.perturbation_n = i == 5 ? 12.5 : 0.0;
      r.trocar_force_n = 0.1 * i;
      w.write(r);
      rows.push_back(r);
    }
    w.finish();
    return rows;
  }
  fs::path dir_;
};

TEST_F(ReplayLogTest, RowsReadBackExactlyAndJointsAreInterpolatedBetweenThem) {
  const auto rows = writeRandom("t.csv", 50);
  const ReplayLog log(path("t.csv"), 7);
  ASSERT_EQ(log.rows(), 50);
  EXPECT_EQ(log.startTime(), 0.0);
  EXPECT_EQ(log.endTime(), rows.back().t_s);
  ReplayState s;
  // at a row: its values to the bit
  log.at(rows[7].t_s, s);
  EXPECT_EQ(s.row, 7);
  for (int j = 0; j < 7; ++j) EXPECT_EQ(s.q[j], rows[7].q_rad[j]);
  for (int j = 0; j < 7; ++j) EXPECT_EQ(s.qd_cmd[j], rows[7].qd_cmd_rad_s[j]);
  EXPECT_EQ(s.rcm_error_m, rows[7].rcm_error_m);
  EXPECT_TRUE(std::isnan(s.path_error_m));  // approach: empty field, NaN
  EXPECT_EQ(s.limited_rows, 3);             // rows 0, 3, 6
  // a quarter between rows 30 and 31: joints a quarter of the way, the rest row 30's
  const double t = rows[30].t_s + 0.25 * (rows[31].t_s - rows[30].t_s);
  log.at(t, s);
  EXPECT_EQ(s.row, 30);
  EXPECT_EQ(s.phase, 1);
  EXPECT_EQ(s.trocar_force_n, rows[30].trocar_force_n);
  for (int j = 0; j < 7; ++j) {
    const double expected = rows[30].q_rad[j] + 0.25 * (rows[31].q_rad[j] - rows[30].q_rad[j]);
    EXPECT_NEAR(s.q[j], expected, 1e-12);
    EXPECT_NE(s.q[j], rows[30].q_rad[j]);
  }
  for (int j = 0; j < 5; ++j) {
    const double expected = rows[30].trocar_q[j] + 0.25 * (rows[31].trocar_q[j] - rows[30].trocar_q[j]);
    EXPECT_NEAR(s.trocar_q[static_cast<std::size_t>(j)], expected, 1e-15);
  }
  // outside the run: clamped to its ends
  log.at(-5.0, s);
  EXPECT_EQ(s.row, 0);
  EXPECT_EQ(s.t_s, 0.0);
  log.at(99.0, s);
  EXPECT_EQ(s.row, 49);
  EXPECT_EQ(s.t_s, rows.back().t_s);
  log.at(rows[5].t_s, s);
  EXPECT_EQ(s.perturbation_n, 12.5);
  EXPECT_EQ(log.rowAt(rows[12].t_s - 1e-9), 11);
}

TEST_F(ReplayLogTest, AFileThatIsNotThisWritersIsRefusedWithOneLine) {
  const std::string head = run::TimeseriesWriter::header(7);
  const auto message = [&](const std::string& name, int dof = 7) {
    try {
      ReplayLog(path(name), dof);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("missing.csv").find("missing.csv: cannot be read"), std::string::npos);
  write("empty.csv", "");
  EXPECT_NE(message("empty.csv").find("empty.csv: empty"), std::string::npos);
  write("old.csv", "t_s,phase,rcm_error_m\n0,0,0\n");
  EXPECT_NE(message("old.csv").find("its columns are not those this rcmsim writes for a 7-joint arm"),
            std::string::npos);
  writeRandom("seven.csv", 3);
  EXPECT_NE(message("seven.csv", 6).find("6-joint arm"), std::string::npos);
  write("header_only.csv", head + "\n");
  EXPECT_NE(message("header_only.csv").find("no rows"), std::string::npos);
  // a row: a field that is not a number, a short row, time going back, an integer column
  // that is not one
  run::TimeseriesRow valid;
  valid.q_rad = control::JointVector::Zero(7);
  valid.qd_cmd_rad_s = control::JointVector::Zero(7);
  char buf[4096];
  const std::string good(buf, run::TimeseriesWriter::formatRow(valid, buf));  // "0,0,...\n"
  const std::string rest = good.substr(good.find(','));                       // ",0,...\n"
  write("word.csv", head + "\n" + good + "abc" + rest);
  EXPECT_NE(message("word.csv").find("line 3, column t_s: 'abc' is not a number"), std::string::npos) << message("word.csv");
  write("short.csv", head + "\n0,1,2\n");
  EXPECT_NE(message("short.csv").find("line 2 has 3 fields"), std::string::npos) << message("short.csv");
  write("back.csv", head + "\n1" + rest + "0.5" + rest);
  EXPECT_NE(message("back.csv").find("line 3: t_s 0.5"), std::string::npos) << message("back.csv");
  write("phase.csv", head + "\n0," + rest.substr(rest.find(',', 1)));  // phase left empty
  EXPECT_NE(message("phase.csv").find("line 2, column phase: expected an integer 0 to 2"), std::string::npos)
      << message("phase.csv");
  write("good.csv", head + "\n" + good);
  EXPECT_EQ(message("good.csv"), "accepted");
  for (const char* f : {"empty.csv", "old.csv", "word.csv", "short.csv", "back.csv", "phase.csv"}) {
    EXPECT_EQ(message(f).find('\n'), std::string::npos) << f;
  }
}

// the replay's claim: a logged instant posed from its CSV row is the plant's own state then
// (breathing.yaml: the tissue moves with the mount, the trocar with its joints)
TEST_F(ReplayLogTest, APoseFromARowIsThePlantsOwnStateAtThatStep) {
  const scenario::Scenario s = scenario::loadScenario(std::string(RCMSIM_SCENARIO_DIR) + "/breathing.yaml");
  ASSERT_EQ(s.output.log_every, 1);
  run::Runner runner(s, RCMSIM_MODEL_DIR);
  const mjModel* m = runner.worldModel().get();
  struct Grab : run::StepObserver {
    long long at{1500};
    std::vector<double> xpos;
    double t{0.0};
    void onStep(const run::StepSample& x) override {
      if (x.k != at) return;
      const mjData* d = x.plant->data();
      xpos.assign(d->xpos, d->xpos + 3 * x.plant->model()->nbody);
      t = x.t_s;
    }
  } grab;
  run::RunOptions opt;
  opt.out_dir = dir_.string();
  opt.max_sim_time = 1.6;
  opt.observer = &grab;
  runner.run(opt);
  ASSERT_FALSE(grab.xpos.empty());
  const ReplayLog log(path("timeseries.csv"), runner.robot().arm.dof);
  ReplayState st;
  log.at(grab.t, st);
  ASSERT_EQ(st.row, grab.at);
  app::PoseView view(runner.worldModel());
  const sim::TrocarMotion motion = runner.simulation().plant().dynamic()->trocarMotion();
  ASSERT_TRUE(motion.active());
  const mjData* d = view.pose(st.q, st.t_s, st.trocar_q, motion);
  const int tissue = mj_name2id(m, mjOBJ_BODY, "tissue");
  const int trocar = mj_name2id(m, mjOBJ_BODY, "trocar");
  double worst = 0.0;
  for (int b = 1; b < m->nbody; ++b) {
    const double e = (Eigen::Vector3d(d->xpos + 3 * b) - Eigen::Vector3d(grab.xpos.data() + 3 * b)).norm();
    if (b == tissue) {
      // the plant moved the plate at its last physics step's start, one timestep earlier
      EXPECT_LT(e, 1e-4) << "tissue";
    } else {
      worst = std::max(worst, e);
    }
  }
  EXPECT_LT(worst, 1e-9);
  // the trocar is off its rest by the breathing: a pose at rest would be wrong
  app::PoseView rest(runner.worldModel());
  const mjData* r = rest.pose(st.q, st.t_s);
  EXPECT_GT((Eigen::Vector3d(r->xpos + 3 * trocar) - Eigen::Vector3d(grab.xpos.data() + 3 * trocar)).norm(), 1e-5);
}

}  // namespace
}  // namespace rcmsim::viewer
