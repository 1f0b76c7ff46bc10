// Drives a VideoRecorder from a run's control steps, in both dynamic and kinematic mode.
#pragma once

#include <memory>
#include <string>

#include "rcmsim/render/video_recorder.hpp"
#include "rcmsim/run/runner.hpp"
#include "rcmsim/sim/mujoco_ptr.hpp"
#include "rcmsim/sim/trocar_motion.hpp"
#include "rcmsim/sim/world_layout.hpp"

namespace rcmsim::app {

/// Poses the world model at given arm joint angles for display only (kinematic mode, snapshots):
/// sets the arm's qpos in a private mjData and runs mj_kinematics + mj_camlight. Never touches a
/// plant's data.
class PoseView {
 public:
  /// Creates a display mjData for `model`.
  explicit PoseView(sim::MjModelShared model);
  /// Poses the arm at q (rad) with the trocar at rest and returns the data.
  mjData* pose(const control::JointVector& q, double t_s);
  /// Poses the arm at q (rad), the trocar's joints at trocar_q (m, m, m, rad, rad: a replay's
  /// recorded ones; NaN ones left at rest) and the tissue plate where `motion` has its anchor at
  /// t_s (a breathing mount), and returns the data.
  mjData* pose(const control::JointVector& q, double t_s, const std::array<double, 5>& trocar_q,
               const sim::TrocarMotion& motion);

 private:
  sim::MjModelShared model_;
  sim::MjDataPtr data_;
  sim::WorldLayout layout_;
};

/// The video of a run: a StepObserver that feeds a render::VideoRecorder. In dynamic mode it
/// renders the plant's own mjData (read-only use); in kinematic mode a PoseView of the world.
class VideoObserver : public run::StepObserver {
 public:
  /// Starts the recorder (throws render::RenderError on bad settings or a missing ffmpeg).
  VideoObserver(sim::MjModelShared model, const render::VideoConfig& config,
                const std::string& output_path, const std::vector<Eigen::Vector3d>& path_W,
                const Eigen::Vector3d& p_WR);
  void onStep(const run::StepSample& s) override;
  /// Closes the video (idempotent).
  void finish() { recorder_.finish(); }
  /// Frames written so far.
  long frames() const { return recorder_.frameCount(); }

 private:
  sim::MjModelShared model_;
  render::VideoRecorder recorder_;
  PoseView view_;
  double fps_{30.0};
  double first_t_{-1.0};
  long frames_due_{0};
};

/// The video settings a scenario's `output:` section asks for.
render::VideoConfig videoConfigFor(const scenario::Scenario& s);

/// What a frame's overlay shows of a step: its time, the controller's phase, the true RCM and
/// path errors and the true tool tip (the video, `rcmsim render` and a viewer fill it here).
render::OverlayState overlayOf(const run::StepSample& s);

}  // namespace rcmsim::app
