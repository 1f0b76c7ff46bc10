// The play head of a replay: the state at an instant of a ReplayLog, with the tool-tip trace and
// the live error figure as they were at that instant.
#pragma once

#include <memory>

#include "rcmsim/render/live_figure.hpp"
#include "rcmsim/render/scene_decor.hpp"
#include "rcmsim/viewer/replay_log.hpp"

namespace rcmsim::viewer {

/// A position in a replay. seek() jumps anywhere (the trace rebuilt from the rows of the last
/// 30 s, the figure from its last kCapacity samples at 30 per simulated second, as the live
/// view and the video take them); advance() moves forward, adding only the rows passed.
class ReplayCursor {
 public:
  /// `log` must outlive the cursor; `decor` (the path and incision already set) gets the trace.
  ReplayCursor(const ReplayLog& log, render::SceneDecor& decor);
  /// Jumps to t (s, clamped to the run).
  void seek(double t_s);
  /// Moves on to t >= the current time (an earlier t seeks).
  void advance(double t_s);
  /// The state at the current instant.
  const ReplayState& state() const { return state_; }
  double time() const { return state_.t_s; }
  render::LiveErrorFigure& figure() { return *figure_; }

 private:
  void feedFigure();

  const ReplayLog& log_;
  render::SceneDecor& decor_;
  std::unique_ptr<render::LiveErrorFigure> figure_;
  ReplayState state_;
  ReplayState scratch_;
  long long figure_row_{0};
  double next_figure_t_{0.0};
};

}  // namespace rcmsim::viewer
