// The replay's seek: any instant of a 60 s run at 1 kHz (docs/performance.md, issue 25: under
// 50 ms). A seek is what `rcmsim view RUN_DIR` does on an arrow key or a time-bar drag before it
// draws: the state at t (bisection, interpolation), the trace and figure rebuilt, the world posed.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <random>

#include "rcmsim/app/video_observer.hpp"
#include "rcmsim/run/runner.hpp"
#include "rcmsim/run/timeseries_writer.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"
#include "rcmsim/viewer/replay_cursor.hpp"

namespace {

using namespace rcmsim;

void BM_ReplaySeek60s(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / ("rcmsim_seek_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string csv = (dir / "timeseries.csv").string();
  std::mt19937 rng(25);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  {
    run::TimeseriesWriter w(csv, 7);
    for (int i = 0; i <= 60000; ++i) {
      run::TimeseriesRow r;
      r.t_s = 0.001 * i;
      r.q_rad = control::JointVector::Zero(7);
      r.qd_cmd_rad_s = control::JointVector::Zero(7);
      for (int j = 0; j < 7; ++j) r.q_rad[j] = 0.3 * std::sin(0.1 * r.t_s + j);
      r.p_WT = Eigen::Vector3d(0.5 + 0.01 * u(rng), 0.01 * u(rng), 0.2);
      r.rcm_error_m = 1e-6;
      for (auto& v : r.trocar_q) v = 1e-5 * u(rng);
      w.write(r);
    }
    w.finish();
  }
  const viewer::ReplayLog log(csv, 7);
  const scenario::Scenario s = scenario::loadScenario(std::string(RCMSIM_SCENARIO_DIR) + "/default.yaml");
  run::Simulation sim(s, RCMSIM_MODEL_DIR);
  app::PoseView view(sim.worldModel());
  render::SceneDecor decor;
  viewer::ReplayCursor cursor(log, decor);
  std::uniform_real_distribution<double> when(0.0, 60.0);
  const sim::TrocarMotion still{};
  for (auto _ : state) {
    cursor.seek(when(rng));
    const viewer::ReplayState& x = cursor.state();
    benchmark::DoNotOptimize(view.pose(x.q, x.t_s, x.trocar_q, still));
  }
  state.counters["rows"] = static_cast<double>(log.rows());
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_ReplaySeek60s)->Unit(benchmark::kMillisecond);

}  // namespace
