// The replay of `rcmsim view RUN_DIR`: the recorded joints of a finished run posed in its world,
// nothing simulated.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "rcmsim/app/interrupt.hpp"
#include "rcmsim/app/scenario_input.hpp"
#include "rcmsim/app/video_observer.hpp"
#include "rcmsim/run/simulation.hpp"
#include "rcmsim/scenario/path_points.hpp"
#include "rcmsim/viewer/pacer.hpp"
#include "rcmsim/viewer/replay_cursor.hpp"
#include "rcmsim/viewer/replay_log.hpp"
#include "view_source.hpp"

namespace rcmsim::viewer {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* phaseName(int phase) {
  switch (phase) {
    case 0: return "approach";
    case 1: return "insertion";
    default: return "done";
  }
}

std::string requireFile(const fs::path& dir, const char* name) {
  const fs::path p = dir / name;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    throw std::runtime_error(dir.string() + ": not a run folder: it has no " + name +
                             " (rcmsim run writes one; view SCENARIO.yaml runs live)");
  }
  return p.string();
}

class ReplaySource final : public ViewSource {
 public:
  explicit ReplaySource(const ViewOptions& o)
      : dir_(o.target),
        s_(app::loadScenarioArgs(requireFile(dir_, "scenario.yaml"), {})),
        sim_(s_, o.model_dir),
        log_(requireFile(dir_, "timeseries.csv"), sim_.robot().arm.dof),
        world_(sim_.worldModel()),
        view_(world_),
        pacer_(s_.control.period),
        cursor_(log_, decor_) {
    if (const sim::DynamicPlant* p = sim_.plant().dynamic()) motion_ = p->trocarMotion();
    velocity_limit_ = sim_.controller().config().limits.velocity;
    decor_.setReferencePath(scenario::pathPointsWorld(s_));
    decor_.setIncisionPoint(s_.trocar.position);
    if (o.video_frame) decor_.setVisible(true, false, true);  // as `rcmsim render --at`: no trace
    pacer_.setSpeed(o.speed);
    // a start instant given: shown paused there
    playing_ = !o.paused && !o.at;
    seek(o.at ? *o.at : log_.startTime());
    std::printf("view: replay of %s (%s, %lld rows, %.3f to %.3f s) at speed %s\n", dir_.string().c_str(),
                s_.name.c_str(), log_.rows(), log_.startTime(), log_.endTime(), speedText().c_str());
    if (o.at && *o.at > log_.endTime() + 0.5 * s_.control.period) {
      std::printf("view: --at %.4f s is past the run's end (%.4f s): shown at its end\n", *o.at, log_.endTime());
    }
  }

  const mjModel* model() const override { return world_.get(); }
  const scenario::Scenario& scenario() const override { return s_; }

  void start(double /*wall_s*/) override { synced_ = false; }

  void tick(double wall_s) override {
    if (!playing_) return;
    if (!synced_) {
      pacer_.sync(wall_s, head_);
      synced_ = true;
    }
    // the play head follows the clock; the pacer counts periods from head_ at the sync
    const long long due = pacer_.due(wall_s, head_);
    if (due <= 0) return;
    // whole periods on from the head, as the run's own times are k * period (no drift)
    const double period = s_.control.period;
    double t = std::isinf(pacer_.speed())
                   ? log_.endTime()
                   : static_cast<double>(std::llround(head_ / period) + due) * period;
    if (t >= log_.endTime()) {
      t = log_.endTime();
      playing_ = false;
      ended_ = true;
      std::printf("view: replay at its end, t = %.4f s\n", t);
    }
    moveTo(t);
  }

  mjData* data() override { return view_.pose(cursor_.state().q, cursor_.state().t_s, cursor_.state().trocar_q, motion_); }

  void hud(HudValues& v) override {
    v.state = playing_ ? "replay" : "replay, paused";
    v.t_s = cursor_.state().t_s;
    v.t_end_s = log_.endTime();
    v.phase = phaseName(cursor_.state().phase);
    v.rcm_error_m = cursor_.state().rcm_error_m;
    v.path_error_m = cursor_.state().path_error_m;
    v.trocar_force_n = cursor_.state().trocar_force_n;
    v.speed_scale = cursor_.state().speed_scale;
    double ratio = 0.0;
    for (int i = 0; i < cursor_.state().qd_cmd.size() && i < velocity_limit_.size(); ++i) {
      ratio = std::max(ratio, std::abs(cursor_.state().qd_cmd[i]) / velocity_limit_[i]);
    }
    v.velocity_ratio = ratio;  // at that row
    v.acceleration_ratio = kNaN;
    v.jerk_ratio = kNaN;
    v.limited_steps = cursor_.state().limited_rows;
    v.perturbation_n = cursor_.state().perturbation_n;
    v.perturbations = -1;
    v.speed = pacer_.speed();
    v.realtime_factor = kNaN;
  }

  render::OverlayState overlay() const override {
    render::OverlayState o;
    o.t_s = cursor_.state().t_s;
    o.phase = phaseName(cursor_.state().phase);
    o.rcm_error_m = cursor_.state().rcm_error_m;
    o.path_error_m = cursor_.state().path_error_m;
    o.p_WT = cursor_.state().p_WT;
    return o;
  }
  const render::SceneDecor& decor() const override { return decor_; }
  render::LiveErrorFigure& figure() override { return cursor_.figure(); }
  bool paused() const override { return !playing_; }

  void togglePause(double /*wall_s*/) override {
    if (!playing_ && head_ >= log_.endTime()) seek(log_.startTime());  // play again from the start
    playing_ = !playing_;
    synced_ = false;
    std::printf("view: replay %s at t = %.4f s\n", playing_ ? "playing" : "paused", head_);
  }

  void arrow(int dir, bool big, double /*wall_s*/) override {
    double t = head_;
    if (big) {
      t += dir * 1.0;
    } else {
      // one logged row on; back from between two rows: to the earlier one
      const long long row = cursor_.state().row;
      const bool between = head_ > log_.timeOf(row);
      const long long i = std::clamp<long long>(dir < 0 && between ? row : row + dir, 0, log_.rows() - 1);
      t = log_.timeOf(i);
    }
    seek(t);
    std::printf("view: seek to t = %.4f s\n", head_);
  }

  void restart(double /*wall_s*/) override {
    seek(log_.startTime());
    std::printf("view: seek to t = %.4f s\n", head_);
  }

  double speed() const override { return pacer_.speed(); }
  void setSpeed(double speed, double /*wall_s*/) override {
    pacer_.setSpeed(speed);
    synced_ = false;
    std::printf("view: speed %s\n", speedText().c_str());
  }
  double time() const override { return head_; }
  std::string outputDir() const override { return dir_.string(); }
  bool ended() const override { return ended_; }
  bool replay() const override { return true; }
  double fraction() const override {
    const double span = log_.endTime() - log_.startTime();
    return span > 0.0 ? (head_ - log_.startTime()) / span : 1.0;
  }
  void seekFraction(double f, double /*wall_s*/) override {
    seek(log_.startTime() + std::clamp(f, 0.0, 1.0) * (log_.endTime() - log_.startTime()));
  }
  int close(bool interrupted) override { return interrupted ? app::interruptExitCode() : 0; }

 private:
  std::string speedText() const {
    if (std::isinf(pacer_.speed())) return "max";
    char b[32];
    std::snprintf(b, sizeof b, "%gx", pacer_.speed());
    return b;
  }

  void seek(double t) {
    cursor_.seek(t);
    head_ = cursor_.time();
    ended_ = false;
    synced_ = false;
  }
  void moveTo(double t) {
    cursor_.advance(t);
    head_ = cursor_.time();
  }

  fs::path dir_;
  scenario::Scenario s_;
  run::Simulation sim_;
  ReplayLog log_;
  sim::MjModelShared world_;
  app::PoseView view_;
  Pacer pacer_;
  sim::TrocarMotion motion_{};
  control::JointVector velocity_limit_;
  render::SceneDecor decor_;
  ReplayCursor cursor_;
  double head_{0.0};
  bool playing_{false};
  bool synced_{false};
  bool ended_{false};
};

}  // namespace

std::unique_ptr<ViewSource> makeReplaySource(const ViewOptions& o) { return std::make_unique<ReplaySource>(o); }

}  // namespace rcmsim::viewer
