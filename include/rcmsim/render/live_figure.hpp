// Small live plot of RCM error and path error drawn into a corner of each video frame.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>

namespace rcmsim::render {

/// A rolling plot of the last kCapacity samples of RCM and path error (µm over s), drawn with
/// mjr_figure. The mjvFigure (about 800 kB) is allocated once; push() and draw() never allocate.
class LiveErrorFigure {
 public:
  static constexpr int kCapacity = 300;  ///< samples kept (10 s at 30 frames/s)

  /// Creates the figure with its colours, title and legend.
  LiveErrorFigure();
  ~LiveErrorFigure();
  LiveErrorFigure(const LiveErrorFigure&) = delete;
  LiveErrorFigure& operator=(const LiveErrorFigure&) = delete;

  /// Adds one sample: time (s), RCM error (m) and path error (m).
  void push(double t_s, double rcm_error_m, double path_error_m);
  /// Number of samples currently held.
  int size() const { return count_; }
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
