// Settings of a recorded video and the checks the command line runs before a simulation starts.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "rcmsim/render/camera_spec.hpp"

namespace rcmsim::render {

/// Video settings (the `video:` block of a scenario).
///
/// Frame sizes must be even (H.264 with yuv420p subsamples chroma by 2): odd sizes are
/// rejected, not rounded. fps counts frames per second of *simulated* time. With side_by_side
/// the output keeps width x height and shows `camera` on the left half and `closeup_camera`
/// on the right half.
struct VideoConfig {
  int width{640};                                            ///< px, even, in [16, 4096]
  int height{480};                                           ///< px, even, in [16, 4096]
  double fps{30.0};                                          ///< frames/s of sim time, (0, 240]
  CameraSpec camera{};                                       ///< main view ("overview")
  bool side_by_side{false};                                  ///< split frame into two views
  CameraSpec closeup_camera{CameraSpec::named("incision")};  ///< right view when side_by_side
  bool shadows{false};                                       ///< light shadows (slower)
  int multisamples{0};  ///< anti-aliasing samples/px, [0, 16]; -1 = model's offsamples (slower)
  bool overlay_text{true};                                   ///< time, phase, errors as text
  bool live_plot{true};                                      ///< corner plot of the errors
  bool draw_path{true};                                      ///< reference path polyline
  bool draw_trace{true};                                     ///< tool-tip trace
  bool draw_incision{true};                                  ///< incision point marker
  double trace_min_spacing_m{2e-4};                          ///< m, trace point spacing, >= 0
  int crf{28};                                               ///< x264 quality, [0, 51]
  std::string preset{"veryfast"};                            ///< x264 preset name
  int ring_frames{4};                                        ///< preallocated frames, [2, 64]

  /// Throws RenderError naming the field, the value and the expectation
  /// (e.g. "video.width: 161 must be even (H.264 yuv420p)").
  void validate() const;
};

/// Returns the full path of `program` found in PATH (or program itself when it contains a
/// '/' and is executable); throws RenderError "<program> not found in PATH ..." otherwise.
std::string findExecutable(const std::string& program);

/// Throws RenderError when dir does not exist, is not a directory or is not writable.
void checkOutputDirectoryWritable(const std::string& dir);

/// Runs every check a video run needs before it starts: config values, camera names against
/// the model, ffmpeg in PATH and a writable output folder. Throws RenderError with a one-line
/// message on the first problem.
void checkVideoPreflight(const mjModel* m, const VideoConfig& config,
                         const std::string& output_dir);

}  // namespace rcmsim::render
