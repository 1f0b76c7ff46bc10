// What a viewer window shows and drives: a live run or the replay of a finished one. Private to
// rcmsim-view.
#pragma once

#include <mujoco/mujoco.h>

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rcmsim/render/live_figure.hpp"
#include "rcmsim/render/overlay_state.hpp"
#include "rcmsim/render/scene_decor.hpp"
#include "rcmsim/scenario/scenario.hpp"
#include "rcmsim/viewer/hud_text.hpp"

namespace rcmsim::viewer {

/// The command line of `rcmsim view` (docs/viewer.md).
struct ViewOptions {
  std::string target;               ///< SCENARIO.yaml (live) or RUN_DIR (replay)
  std::vector<std::string> params;  ///< --param KEY=VALUE (live)
  std::string out_dir;              ///< --out (live; default runs/<name>)
  std::string model_dir;            ///< --model-dir
  double speed{1.0};                ///< --speed (+inf: max)
  std::optional<double> max_time;   ///< s, --max-time (live)
  int width{1280};                  ///< px, --size
  int height{720};                  ///< px
  bool paused{false};               ///< --paused: start paused
  bool close_at_end{false};         ///< --close-at-end: exit once the run (or replay) ends
  std::optional<double> at;         ///< s, --at: the replay's start instant
  bool video_frame{false};          ///< --video-frame: draw what `rcmsim render --at` draws
  bool plots{true};                 ///< --no-plots turns the figures off (live)
};

/// A live run or a replay, as the window loop sees it. Times in s.
class ViewSource {
 public:
  virtual ~ViewSource() = default;
  virtual const mjModel* model() const = 0;
  virtual const scenario::Scenario& scenario() const = 0;
  /// The window is open and its loop starts at wall_s: the clock starts here.
  virtual void start(double wall_s) = 0;
  /// Advances to wall time wall_s (live: the control steps due, within a time budget; replay:
  /// the play head).
  virtual void tick(double wall_s) = 0;
  /// The state to draw, poses up to date.
  virtual mjData* data() = 0;
  /// The HUD's values now.
  virtual void hud(HudValues& v) = 0;
  /// The video overlay's values now (what `rcmsim render --at` prints).
  virtual render::OverlayState overlay() const = 0;
  virtual const render::SceneDecor& decor() const = 0;
  virtual render::LiveErrorFigure& figure() = 0;
  virtual bool paused() const = 0;
  virtual void togglePause(double wall_s) = 0;
  /// The arrow keys: live, right steps one control period while paused; replay, seeks one
  /// logged row (big: 1 s) in direction dir (+1, -1).
  virtual void arrow(int dir, bool big, double wall_s) = 0;
  /// Backspace: live, restarts the run; replay, back to the start.
  virtual void restart(double wall_s) = 0;
  virtual double speed() const = 0;
  virtual void setSpeed(double speed, double wall_s) = 0;
  /// The simulated (or replayed) time now.
  virtual double time() const = 0;
  /// Where screenshots go.
  virtual std::string outputDir() const = 0;
  /// The run has ended (live: outputs written) or the replay reached its end.
  virtual bool ended() const = 0;
  virtual bool replay() const = 0;
  /// Wall time of a live run's last step (NaN: not ended, or a replay).
  virtual double endWall() const { return std::numeric_limits<double>::quiet_NaN(); }
  /// Replay: the play head as a fraction of the run, and a seek to one.
  virtual double fraction() const { return 0.0; }
  virtual void seekFraction(double /*f*/, double /*wall_s*/) {}
  /// Live: push with `pert` (mjv_applyPerturbForce at every control step; null: release).
  /// Returns false, with the reason, where no push is possible.
  virtual bool push(const mjvPerturb* /*pert*/, std::string& why) {
    why = "a replay is not simulated: nothing can be pushed";
    return false;
  }
  /// The window closed (or the viewer was interrupted): ends what runs and returns the exit
  /// status.
  virtual int close(bool interrupted) = 0;
};

/// The live run of o.target (throws with one line on bad input: the scenario, the output folder).
std::unique_ptr<ViewSource> makeLiveSource(const ViewOptions& o);
/// The replay of the run folder o.target (throws with one line on a bad folder).
std::unique_ptr<ViewSource> makeReplaySource(const ViewOptions& o);

}  // namespace rcmsim::viewer
