// The live run of `rcmsim view SCENARIO.yaml`: a Simulation stepped from the window's frame loop
// through app::FolderRun, paced to the wall clock, pushed by the mouse.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "rcmsim/app/folder_run.hpp"
#include "rcmsim/app/interrupt.hpp"
#include "rcmsim/app/scenario_input.hpp"
#include "rcmsim/app/video_observer.hpp"
#include "rcmsim/run/model_paths.hpp"
#include "rcmsim/run/run_outcome.hpp"
#include "rcmsim/run/runner.hpp"
#include "rcmsim/scenario/geometry_warnings.hpp"
#include "rcmsim/scenario/path_points.hpp"
#include "rcmsim/viewer/pacer.hpp"
#include "view_source.hpp"
#include "wall_clock.hpp"

namespace rcmsim::viewer {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kStepBudgetS = 0.030;  // wall time of control steps between two frames at most
constexpr double kMaxLagS = 0.25;       // s of simulated time the run may owe the clock
constexpr double kFigureFps = 30.0;     // the live figure's samples per simulated second (the video's)
constexpr double kMaxPushN = 50.0;      // N, the largest push of the mouse (docs/viewer.md)

class LiveSource final : public ViewSource {
 public:
  explicit LiveSource(const ViewOptions& o) : o_(o), s_(app::loadScenarioArgs(o.target, o.params)), pacer_(s_.control.period) {
    run::checkStepBudget(s_, o.max_time, run::kDefaultMaxControlSteps);
    fo_.out_dir = o.out_dir.empty() ? "runs/" + s_.name : o.out_dir;
    app::checkOutputFolderUsable(fo_.out_dir);
    robot_ = std::make_shared<const run::RobotSetup>(
        run::setupRobot(s_, o.model_dir.empty() ? run::findModelDir() : o.model_dir));
    runner_ = std::make_unique<run::Runner>(s_, o.model_dir, nullptr, run::ControllerFactory{}, robot_);
    world_ = runner_->worldModel();
    fo_.plots = s_.output.plots && o.plots;
    fo_.video = false;  // the window is the view; `rcmsim run --video` writes the video
    fo_.max_time = o.max_time;
    fo_.stop = app::interruptFlag();
    app::checkFolderRun(*runner_, fo_);
    for (const std::string& w : robot_->warnings) std::fprintf(stderr, "rcmsim: %s\n", w.c_str());
    for (const std::string& w : scenario::geometryWarnings(s_)) std::fprintf(stderr, "rcmsim: %s\n", w.c_str());
    view_ = std::make_unique<app::PoseView>(world_);
    decor_.setReferencePath(scenario::pathPointsWorld(s_));
    decor_.setIncisionPoint(s_.trocar.position);
    if (o.video_frame) decor_.setVisible(true, false, true);  // as `rcmsim render --at`: no trace
    pacer_.setSpeed(o.speed);
    paused_ = o.paused;
    std::printf("view: live %s (%s, %s mode) at speed %s, outputs to %s/\n", o.target.c_str(),
                s_.name.c_str(), scenario::toString(s_.mode), speedText(o.speed).c_str(), fo_.out_dir.c_str());
  }

  const mjModel* model() const override { return world_.get(); }
  const scenario::Scenario& scenario() const override { return s_; }

  void start(double wall_s) override {
    // the folder is prepared (an earlier run's outputs removed) only once the window is open
    folder_ = std::make_unique<app::FolderRun>(*runner_, fo_);
    begin();
    pacer_.sync(wall_s, lastStepTime());
    rate_wall0_ = wall_s;
  }

  void tick(double wall_s) override {
    if (ended_ || paused_) return;
    long long due = pacer_.due(wall_s, lastStepTime());
    const double budget_end = wallNow() + kStepBudgetS;
    while (due-- > 0 && !ended_) {
      stepOnce();
      if (wallNow() > budget_end) break;
    }
    if (!ended_) pacer_.limitLag(wall_s, lastStepTime(), kMaxLagS);
    // the rate over about a second of wall time
    if (wall_s - rate_wall0_ >= 1.0) {
      rate_ = (sim().time() - rate_sim0_) / (wall_s - rate_wall0_);
      rate_wall0_ = wall_s;
      rate_sim0_ = sim().time();
    }
  }

  mjData* data() override {
    run::Simulation& sm = sim();
    if (sim::DynamicPlant* p = sm.plant().dynamic()) return p->data();
    return view_->pose(sm.hasSample() ? *sm.sample().truth.q : robot_->initial_q, sm.time());
  }

  void hud(HudValues& v) override {
    run::Simulation& sm = sim();
    const run::RunMetrics m = ended_ ? final_ : sm.result();
    v.state = ended_ ? ended_text_.c_str() : (paused_ ? "paused" : "running");
    v.t_s = sm.time();
    v.t_end_s = sm.endTime();
    if (sm.hasSample()) {
      const run::StepSample& x = sm.sample();
      v.phase = control::toString(x.phase());
      v.rcm_error_m = x.truth.rcm_error_m;
      v.path_error_m = x.truth.path_error_m;
      v.trocar_force_n = x.truth.trocar_force_n;
      v.speed_scale = x.belief.control->speed_scale;
      v.perturbation_n = x.truth.perturbation_n;
      if (x.truth.clearance != nullptr) v.clearance_m = x.truth.clearance->distance_m;
    } else {
      v.phase = "approach";
      v.path_error_m = kNaN;
      v.trocar_force_n = sm.plant().hasTrocar() ? 0.0 : kNaN;
    }
    v.velocity_ratio = m.max_velocity_ratio;
    v.acceleration_ratio = m.max_acceleration_ratio;
    v.jerk_ratio = m.max_jerk_ratio;
    v.limited_steps = m.limited_steps;
    v.perturbations = m.perturbations;
    v.speed = pacer_.speed();
    v.realtime_factor = rate_;
  }

  render::OverlayState overlay() const override {
    const run::Simulation& sm = runner_->simulation();
    if (!sm.hasSample()) return {};
    return app::overlayOf(sm.sample());
  }
  const render::SceneDecor& decor() const override { return decor_; }
  render::LiveErrorFigure& figure() override { return *figure_; }
  bool paused() const override { return paused_; }

  void togglePause(double wall_s) override {
    paused_ = !paused_;
    if (!paused_) pacer_.sync(wall_s, lastStepTime());
    rate_wall0_ = wall_s;
    rate_sim0_ = sim().time();
    std::printf("view: %s at t = %.4f s\n", paused_ ? "paused" : "resumed", sim().time());
  }

  void arrow(int dir, bool /*big*/, double /*wall_s*/) override {
    if (dir < 0) {
      std::printf("view: a live run cannot step back (backspace restarts it)\n");
      return;
    }
    if (!paused_) {
      std::printf("view: the right arrow steps a paused run (space pauses)\n");
      return;
    }
    if (ended_) {
      std::printf("view: the run has ended\n");
      return;
    }
    stepOnce();
    std::printf("view: step to t = %.4f s\n", sim().time());
  }

  void restart(double wall_s) override {
    // the new run is built before the old one goes: a restart that fails leaves the run as it was
    std::unique_ptr<run::Runner> runner;
    std::unique_ptr<app::FolderRun> folder;
    try {
      runner = std::make_unique<run::Runner>(s_, o_.model_dir, world_, run::ControllerFactory{}, robot_);
      folder_.reset();  // its temporary CSV goes before the folder is prepared again
      folder = std::make_unique<app::FolderRun>(*runner, fo_);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rcmsim: error: restart failed: %s\n", e.what());
      if (!folder_) {
        // the old run was dropped: nothing runs any more
        ended_ = true;
        failed_ = true;
        ended_text_ = "restart failed";
      }
      return;
    }
    pert_ = nullptr;
    folder_ = std::move(folder);
    runner_ = std::move(runner);
    begin();
    (void)wall_s;
    std::printf("view: restarted at t = 0 (outputs to %s/ again)\n", fo_.out_dir.c_str());
  }

  double speed() const override { return pacer_.speed(); }
  void setSpeed(double speed, double wall_s) override {
    pacer_.setSpeed(speed);
    pacer_.sync(wall_s, lastStepTime());
    std::printf("view: speed %s\n", speedText(speed).c_str());
  }
  double time() const override { return runner_->simulation().time(); }
  std::string outputDir() const override { return fo_.out_dir; }
  bool ended() const override { return ended_; }
  bool replay() const override { return false; }
  double endWall() const override { return end_wall_; }

  bool push(const mjvPerturb* pert, std::string& why) override {
    if (pert == nullptr) {
      if (pert_ != nullptr) {
        sim().clearPerturbation();
        std::printf("view: push released at t = %.4f s (peak %.2f N)\n", sim().time(), push_peak_n_);
      }
      pert_ = nullptr;
      return true;
    }
    if (!sim().plant().hasTrocar()) {
      why = "the kinematic plant has no bodies to push (mode: dynamic)";
      return false;
    }
    if (ended_) {
      why = "the run has ended (backspace restarts it)";
      return false;
    }
    pert_ = pert;
    push_peak_n_ = 0.0;
    std::printf("view: push on body %s at t = %.4f s\n", mj_id2name(world_.get(), mjOBJ_BODY, pert->select),
                sim().time());
    return true;
  }

  int close(bool interrupted) override {
    if (!folder_ && !ended_) return run::toInt(run::ExitCode::kBadInput);  // the window never opened
    if (!ended_) {
      sim().abort(interrupted ? "interrupted" : "closed");
      finishRun();
      std::printf("view: %s at t = %.4f s: outputs in %s/ (marked %s)\n",
                  interrupted ? "interrupted" : "closed", final_.sim_time_s, fo_.out_dir.c_str(),
                  interrupted ? "interrupted" : "closed");
    }
    if (failed_) return run::toInt(run::ExitCode::kAborted);
    if (interrupted) return app::interruptExitCode();
    return run::exitCodeOf(final_);
  }

 private:
  run::Simulation& sim() { return runner_->simulation(); }
  double lastStepTime() {
    return sim().hasSample() ? sim().time() : -s_.control.period;
  }
  static std::string speedText(double speed) {
    if (std::isinf(speed)) return "max";
    char b[32];
    std::snprintf(b, sizeof b, "%gx", speed);
    return b;
  }

  // a run's display state at its start
  void begin() {
    decor_.clearTrace();
    figure_ = std::make_unique<render::LiveErrorFigure>();
    next_figure_t_ = 0.0;
    phase_ = control::Phase::Approach;
    ended_ = false;
    failed_ = false;
    end_wall_ = kNaN;
    rate_ = kNaN;
    rate_wall0_ = wallNow();
    rate_sim0_ = 0.0;
    pacer_.sync(wallNow(), -s_.control.period);  // step 0 (t = 0) is due one period on
  }

  void stepOnce() {
    run::Simulation& sm = sim();
    if (pert_ != nullptr && pert_->select > 0) {
      // the mouse spring on the selected body (MuJoCo's own), as a wrench the simulation
      // applies and records
      mjData* d = sm.plant().dynamic()->data();
      mjv_applyPerturbForce(world_.get(), d, pert_);
      Eigen::Matrix<double, 6, 1> w;
      for (int i = 0; i < 6; ++i) w[i] = d->xfrc_applied[6 * pert_->select + i];
      // MuJoCo's spring pulls with the mass of the whole arm behind it: hundreds of newtons
      // for a few pixels of drag against stiff servos. A hand's push is capped, direction kept.
      const double f = w.head<3>().norm();
      if (f > kMaxPushN) w *= kMaxPushN / f;
      sm.setPerturbation(pert_->select, w);
      push_peak_n_ = std::max(push_peak_n_, w.head<3>().norm());
    }
    const bool more = folder_->advance();
    if (sm.hasSample()) {
      const run::StepSample& x = sm.sample();
      if (x.phase() != phase_) {
        phase_ = x.phase();
        std::printf("view: phase %s at t = %.4f s\n", control::toString(phase_), x.t_s);
      }
      decor_.pushTipPoint(x.truth.p_WT);
      if (x.truth.clearance != nullptr) {
        decor_.setClearanceLine(std::isfinite(x.truth.clearance->distance_m), x.truth.clearance->p_W_part,
                                x.truth.clearance->p_W_body);
      }
      if (x.t_s + 1e-9 >= next_figure_t_) {
        figure_->push(x.t_s, x.truth.rcm_error_m, x.truth.path_error_m);
        next_figure_t_ += 1.0 / kFigureFps;
      }
    }
    if (!more) {
      end_wall_ = wallNow();
      finishRun();
      std::printf("view: run ended (%s) at t = %.4f s: outputs in %s/\n",
                  final_.completed ? final_.end_reason.c_str() : ("ABORTED: " + final_.abort_reason).c_str(),
                  final_.sim_time_s, fo_.out_dir.c_str());
      std::fputs(run::metricsSummary(final_).c_str(), stdout);
      if (!o_.close_at_end) std::printf("view: the window stays open on the run's end: close it to exit\n");
    }
  }

  void finishRun() {
    ended_ = true;
    pert_ = nullptr;
    try {
      final_ = folder_->finish();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rcmsim: error: run failed: %s\n", e.what());
      final_ = sim().result();
      failed_ = true;
    }
    ended_text_ = final_.completed ? "ended (" + final_.end_reason + ")"
                                   : "ended (" + final_.abort_reason.substr(0, 40) + ")";
    fflush(stdout);
  }

  ViewOptions o_;
  scenario::Scenario s_;
  Pacer pacer_;
  app::FolderRunOptions fo_;
  std::shared_ptr<const run::RobotSetup> robot_;
  sim::MjModelShared world_;
  std::unique_ptr<run::Runner> runner_;
  std::unique_ptr<app::FolderRun> folder_;
  std::unique_ptr<app::PoseView> view_;
  render::SceneDecor decor_;
  std::unique_ptr<render::LiveErrorFigure> figure_;
  const mjvPerturb* pert_{nullptr};
  control::Phase phase_{control::Phase::Approach};
  double push_peak_n_{0.0};
  double next_figure_t_{0.0};
  bool paused_{false};
  bool ended_{false};
  bool failed_{false};
  run::RunMetrics final_;
  std::string ended_text_;
  double rate_{kNaN};
  double end_wall_{kNaN};
  double rate_wall0_{0.0};
  double rate_sim0_{0.0};
};

}  // namespace

std::unique_ptr<ViewSource> makeLiveSource(const ViewOptions& o) { return std::make_unique<LiveSource>(o); }

}  // namespace rcmsim::viewer
