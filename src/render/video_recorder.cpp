#include "rcmsim/render/video_recorder.hpp"

#include <cmath>

#include "rcmsim/render/live_figure.hpp"
#include "rcmsim/render/render_error.hpp"
#include "rcmsim/render/scene_decor.hpp"
#include "rcmsim/render/scene_renderer.hpp"
#include "rcmsim/render/video_encoder.hpp"

namespace rcmsim::render {

namespace {

// validates before any resource is created, so bad input never starts ffmpeg
const VideoConfig& checked(const mjModel* m, const VideoConfig& config) {
  config.validate();
  config.camera.validateAgainst(m, "video.camera");
  if (config.side_by_side) config.closeup_camera.validateAgainst(m, "video.closeup_camera");
  return config;
}

RendererOptions rendererOptions(const VideoConfig& c) {
  RendererOptions o;
  o.shadows = c.shadows;
  o.multisamples = c.multisamples;
  return o;
}

EncoderSettings encoderSettings(const VideoConfig& c) {
  EncoderSettings e;
  e.width = c.width;
  e.height = c.height;
  e.fps = c.fps;
  e.crf = c.crf;
  e.preset = c.preset;
  e.ring_frames = c.ring_frames;
  return e;
}

}  // namespace

struct VideoRecorder::Impl {
  Impl(const mjModel* m, const VideoConfig& c, const std::string& path)
      : config(checked(m, c)),
        renderer(m, c.width, c.height, rendererOptions(c)),
        decor(DecorStyle{}, c.trace_min_spacing_m),
        encoder(path, encoderSettings(c)) {
    FrameLayout layout;
    layout.main = c.camera;
    layout.side_by_side = c.side_by_side;
    layout.second = c.closeup_camera;
    layout.overlay_text = c.overlay_text;
    layout.live_plot = c.live_plot;
    renderer.setLayout(layout);
    decor.setVisible(c.draw_path, c.draw_trace, c.draw_incision);
  }

  VideoConfig config;
  SceneRenderer renderer;
  SceneDecor decor;
  LiveErrorFigure figure;
  VideoEncoder encoder;
  bool started{false};
  double t0_s{0.0};
  long next_frame{0};  // index of the next frame due
  long rendered{0};
};

VideoRecorder::VideoRecorder(const mjModel* m, const VideoConfig& config,
                             const std::string& output_path)
    : impl_(std::make_unique<Impl>(m, config, output_path)) {}

VideoRecorder::~VideoRecorder() = default;

void VideoRecorder::setReferencePath(const std::vector<Eigen::Vector3d>& points_W) {
  impl_->decor.setReferencePath(points_W);
}

void VideoRecorder::setIncisionPoint(const Eigen::Vector3d& p_WR) {
  impl_->decor.setIncisionPoint(p_WR);
}

bool VideoRecorder::update(double t_s, mjData* d, const OverlayState& overlay) {
  Impl& s = *impl_;
  if (!std::isfinite(t_s)) return false;
  if (!s.started) {
    s.started = true;
    s.t0_s = t_s;
    s.next_frame = 0;
  }
  s.decor.pushTipPoint(overlay.p_WT);
  s.decor.setClearanceLine(overlay.has_clearance, overlay.clearance_a_W, overlay.clearance_b_W);

  // frames due up to now: k with t0 + k / fps <= t (a small slack absorbs rounding of t)
  const double k_now = std::floor((t_s - s.t0_s) * s.config.fps + 1e-6);
  if (k_now < static_cast<double>(s.next_frame)) return false;
  const long last_due = static_cast<long>(k_now);
  const int repeat = static_cast<int>(last_due - s.next_frame + 1);
  s.next_frame = last_due + 1;

  // render once, show it for every due time crossed
  s.figure.push(t_s, overlay.rcm_error_m, overlay.path_error_m);
  unsigned char* rgb = s.encoder.acquireFrame();
  s.renderer.renderFrame(d, &s.decor, &overlay, &s.figure, rgb);
  s.encoder.commitFrame(repeat);
  ++s.rendered;
  return true;
}

void VideoRecorder::finish() { impl_->encoder.finish(); }

long VideoRecorder::frameCount() const {
  // frames queued = frames due so far
  return impl_->started ? impl_->next_frame : 0;
}

long VideoRecorder::renderedFrameCount() const { return impl_->rendered; }

double VideoRecorder::encoderBlockedSeconds() const { return impl_->encoder.blockedSeconds(); }

}  // namespace rcmsim::render
