// Small live plot of RCM error and path error drawn into a corner of each video frame.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>

namespace rcmsim::render {

/// A rolling plot of the last kCapacity samples of RCM and path error (log10 of µm over s, floored
/// at 1 nm = -3, so that the insertion's micrometres stay readable after the approach's
/// centimetres), drawn with mjr_figure. The mjvFigure (about 800 kB) is allocated once; push() and draw() never allocate.
class LiveErrorFigure {
 public:
  static constexpr int kCapacity = 300;  ///< samples kept (10 s at 30 frames/s)

  /// Creates the figure with its colours, title and legend.
  LiveErrorFigure();
  ~LiveErrorFigure();
  LiveErrorFigure(const LiveErrorFigure&) = delete;
  LiveErrorFigure& operator=(const LiveErrorFigure&) = delete;

  /// The plotted value of an error (m): log10 of it in um, floored at -3 (1 nm; also for 0 and
  /// a non-finite error).
  static float plotValue(double error_m);
  /// Adds one sample: time (s), RCM error (m) and path error (m).
  void push(double t_s, double rcm_error_m, double path_error_m);
  /// Number of samples currently held.
  int size() const { return count_; }
  /// The plotted RCM value of the newest sample (plotValue of its error); 0 when empty.
  float newestRcmValue() const { return count_ ? rcm_um_[(head_ + kCapacity - 1) % kCapacity] : 0.0f; }
  /// Draws the figure into viewport of the current framebuffer of con.
  void draw(const mjrRect& viewport, const mjrContext* con);

 private:
  std::unique_ptr<mjvFigure> fig_;
  double t_[kCapacity]{};
  float rcm_um_[kCapacity]{};
  float path_um_[kCapacity]{};
  int head_{0};
  int count_{0};
};

}  // namespace rcmsim::render
