// Records a video of a running simulation: renders a frame whenever sim time crosses a frame.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "rcmsim/render/overlay_state.hpp"
#include "rcmsim/render/video_config.hpp"

namespace rcmsim::render {

/// Records DIR/video.mp4 (or any path) while a simulation runs.
///
/// Call update() at every control step. Frame k is due at t0 + k/fps, t0 being the time of the
/// first update; when an update crosses one or more due times, one frame is rendered and
/// repeated as many times as due times were crossed, so the video plays in simulated time
/// (frame count = duration * fps + 1 from t0). The tool-tip trace is fed from overlay.p_WT at
/// every update. Rendering reads mjData and never changes the physics. Preconditions: model
/// and data outlive the recorder; all calls come from one thread. An exception that unwinds
/// the recorder still leaves a playable video of the frames so far (the destructor finishes).
class VideoRecorder {
 public:
  /// Validates config, checks camera names against m and starts the encoder; throws
  /// RenderError on bad input or when ffmpeg cannot start.
  VideoRecorder(const mjModel* m, const VideoConfig& config, const std::string& output_path);
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  /// Sets the reference path drawn in the scene (world, m); call before the run.
  void setReferencePath(const std::vector<Eigen::Vector3d>& points_W);
  /// Sets the nominal incision point marker (world, m).
  void setIncisionPoint(const Eigen::Vector3d& p_WR);

  /// Feeds one control step at sim time t_s (s); renders and queues a frame when one is due.
  /// Returns true when a frame was rendered. Allocates nothing.
  bool update(double t_s, mjData* d, const OverlayState& overlay);

  /// Flushes and closes the video; idempotent; throws RenderError when ffmpeg failed.
  void finish();

  /// Frames queued to the encoder so far (repeats counted).
  long frameCount() const;
  /// Frames actually rendered so far (repeats not counted).
  long renderedFrameCount() const;
  /// Seconds spent blocked waiting for the encoder.
  double encoderBlockedSeconds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rcmsim::render
