#include "rcmsim/run/runner.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "rcmsim/run/timeseries_writer.hpp"

namespace rcmsim::run {
namespace {

// prints "[#####.....] 12.3/60.0 s insertion rcm 1.2e-05 m path 3.4e-06 m" over one line
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled) {}
  void update(double t, double t_end, const char* phase, double rcm, double path_err) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const int width = 30;
    const double frac = t_end > 0 ? std::min(1.0, t / t_end) : 1.0;
    const int fill = static_cast<int>(frac * width);
    char bar[width + 1];
    for (int i = 0; i < width; ++i) bar[i] = i < fill ? '#' : '.';
    bar[width] = '\0';
    // the path error is undefined before the insertion: a dash, not a false zero
    char path_text[32] = "       -";
    if (std::isfinite(path_err)) std::snprintf(path_text, sizeof path_text, "%8.2e", path_err);
    std::fprintf(stderr, "\r[%s] %7.2f/%.2f s %-9s rcm %8.2e m path %s m", bar, t, t_end, phase,
                 rcm, path_text);
    std::fflush(stderr);
    printed_ = true;
  }
  void finish() {
    if (printed_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  bool printed_{false};
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace

void fillTimeseriesRow(const StepSample& sample, TimeseriesRow& row) {
  const control::ControlStepResult& c = *sample.belief.control;
  const Truth& tr = sample.truth;
  row.t_s = sample.t_s;
  row.phase = static_cast<int>(c.phase);
  row.rcm_error_m = tr.rcm_error_m;
  row.path_error_m = tr.path_error_m;
  row.alignment_error = c.e1_norm;
  row.tip_to_incision_m = tr.tip_to_incision_m;
  row.path_progress = c.path_progress;
  row.p_WT = tr.p_WT;
  row.q_rad = *tr.q;
  row.qd_cmd_rad_s = c.qd_cmd;
  row.trocar_force_n = tr.trocar_force_n;
  row.trocar_displacement_m = tr.trocar_displacement_m;
  row.status = static_cast<int>(c.status);
  row.speed_scale = c.speed_scale;
  row.limited = c.limited;
  row.belief_rcm_error_m = c.rcm_error_m;
  row.belief_path_error_m =
      c.phase == control::Phase::Approach ? std::numeric_limits<double>::quiet_NaN() : c.path_error_m;
  row.belief_p_WR = sample.belief.p_WR;
  row.trocar_q = tr.trocar_q;
  row.perturbation_n = tr.perturbation_n;
  row.clearance_m =
      tr.clearance != nullptr ? tr.clearance->distance_m : std::numeric_limits<double>::quiet_NaN();
}

Runner::Runner(const scenario::Scenario& s, const std::string& model_dir, sim::MjModelShared world,
               const ControllerFactory& factory, std::shared_ptr<const RobotSetup> robot)
    : sim_(s, model_dir, std::move(world), factory, std::move(robot)) {}

// one pass of a run: its options, CSV, progress line and clock
struct Runner::Pass {
  explicit Pass(const RunOptions& o) : opt(o), progress(o.progress) {}
  RunOptions opt;
  std::unique_ptr<TimeseriesWriter> csv;
  ProgressLine progress;
  TimeseriesRow row;
  std::chrono::steady_clock::time_point wall_start{};
  bool over{false};
};

Runner::~Runner() = default;

RunMetrics Runner::run(const RunOptions& opt) {
  start(opt);
  while (advance()) {
  }
  return finish();
}

void Runner::start(const RunOptions& opt) {
  if (ran_) throw std::logic_error("Runner::run() may be called once");
  const scenario::Scenario& s = sim_.scenario();
  checkStepBudget(s, opt.max_sim_time, opt.max_steps);
  ran_ = true;
  sim_.setMaxSimTime(opt.max_sim_time);
  pass_ = std::make_unique<Pass>(opt);
  if (!opt.out_dir.empty()) {
    pass_->csv = std::make_unique<TimeseriesWriter>(opt.out_dir + "/timeseries.csv", sim_.robot().arm.dof);
  }
  pass_->wall_start = std::chrono::steady_clock::now();
}

bool Runner::advance() {
  if (!pass_) throw std::logic_error("Runner::advance() before start()");
  Pass& p = *pass_;
  if (p.over || sim_.done()) {
    p.over = true;
    return false;
  }
  const RunOptions& opt = p.opt;
  // one step; each way out of it ends the pass
  const auto stepped = [&]() {
    if (opt.stop != nullptr && opt.stop->load(std::memory_order_relaxed) != 0) {
      sim_.abort("interrupted");
      return false;
    }
    if (opt.command == nullptr) return sim_.step();
    const Observation& o = sim_.observation();
    if (sim_.done()) return false;  // the plant step to t_k failed
    const control::JointVector* qd = nullptr;
    try {
      qd = &opt.command->command(o);
    } catch (const std::exception& e) {
      sim_.abort(std::string("controller failed: ") + e.what());
      return false;
    }
    return sim_.step(*qd);
  };
  if (!stepped()) {
    p.over = true;
    return false;
  }
  const StepSample& sample = sim_.sample();
  if ((p.csv || opt.rows) && sample.k % sim_.scenario().output.log_every == 0) {
    fillTimeseriesRow(sample, p.row);
    if (p.csv) p.csv->write(p.row);
    if (opt.rows) opt.rows->onRow(p.row);
  }
  if (opt.observer) {
    try {
      opt.observer->onStep(sample);
    } catch (const std::exception& e) {
      // an observer that fails (a video encoder that died) ends the run at once
      sim_.abort(std::string("output failed: ") + e.what());
      p.over = true;
      return false;
    }
  }
  if (!sample.stopping) {
    p.progress.update(sample.t_s, sim_.endTime(), control::toString(sample.phase()),
                      sample.truth.rcm_error_m, sample.truth.path_error_m);
  }
  if (sim_.done()) p.over = true;
  return !p.over;
}

void Runner::abandon() { pass_.reset(); }

RunMetrics Runner::finish() {
  if (!pass_) throw std::logic_error("Runner::finish() before start()");
  Pass& p = *pass_;
  if (!sim_.done()) sim_.abort("stopped before its end");
  p.progress.finish();
  // the CSV's last rows are formatted and flushed by its writer thread: part of the run's time
  if (p.csv) p.csv->finish();
  RunMetrics m = sim_.result();
  m.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - p.wall_start).count();
  pass_.reset();
  return m;
}

}  // namespace rcmsim::run
