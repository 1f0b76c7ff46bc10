// Paces a simulation to the wall clock times a speed factor, from a window's frame loop.
#pragma once

namespace rcmsim::viewer {

/// Which simulated time a live view should have reached: sim0 + speed * (wall - wall0), with
/// the clock re-synchronised on every pause, resume, speed change and restart. The frame loop
/// runs the control steps that are due (every one of them: physics steps are never skipped)
/// and draws a frame in between; when it cannot keep up it draws fewer frames, and when even
/// the steps alone cannot keep up, limitLag() lets the simulation fall behind instead of
/// bursting later. Times in s.
class Pacer {
 public:
  /// `period_s` (> 0): the control period.
  explicit Pacer(double period_s);
  /// Speed factor (> 0; +infinity: as fast as the machine steps). Takes effect from sync().
  void setSpeed(double speed);
  double speed() const { return speed_; }
  /// Restarts the clock: simulated time sim_s is reached at wall time wall_s.
  void sync(double wall_s, double sim_s);
  /// The control steps due at wall_s for a simulation at sim_s (>= 0; with infinite speed a
  /// large number, for the caller's time budget to bound).
  long long due(double wall_s, double sim_s) const;
  /// The simulation is more than lag_s behind its target at wall_s: moves the clock so that it
  /// is lag_s behind at most. Returns true when it moved.
  bool limitLag(double wall_s, double sim_s, double lag_s);

 private:
  double period_;
  double speed_{1.0};
  double wall0_{0.0};
  double sim0_{0.0};
};

}  // namespace rcmsim::viewer
