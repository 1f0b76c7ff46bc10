#include "rcmsim/app/video_observer.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace rcmsim::app {

PoseView::PoseView(sim::MjModelShared model)
    : model_(std::move(model)), data_(mj_makeData(model_.get())), layout_(sim::resolveWorldLayout(model_.get())) {}

mjData* PoseView::pose(const control::JointVector& q, double t_s) {
  mjData* d = data_.get();
  for (int i = 0; i < layout_.dof && i < q.size(); ++i) d->qpos[layout_.arm_qpos[i]] = q[i];
  d->time = t_s;
  mj_kinematics(model_.get(), d);
  mj_comPos(model_.get(), d);
  mj_camlight(model_.get(), d);
  return d;
}

mjData* PoseView::pose(const control::JointVector& q, double t_s,
                       const std::array<double, 5>& trocar_q, const sim::TrocarMotion& motion) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  for (int i = 0; i < layout_.dof && i < q.size(); ++i) d->qpos[layout_.arm_qpos[i]] = q[i];
  const int adr[5] = {layout_.trocar_qpos[0], layout_.trocar_qpos[1], layout_.trocar_qpos[2],
                      layout_.trocar_tilt_qpos[0], layout_.trocar_tilt_qpos[1]};
  for (int i = 0; i < 5; ++i) {
    const double v = trocar_q[static_cast<std::size_t>(i)];
    d->qpos[adr[i]] = std::isfinite(v) ? v : m->qpos0[adr[i]];
  }
  // the tissue plate (a mocap body) with the breathing anchor, as the plant moves it
  if (layout_.tissue_mocap >= 0) {
    const int b = layout_.tissue_body;
    const Eigen::Vector3d p0(m->body_pos[3 * b], m->body_pos[3 * b + 1], m->body_pos[3 * b + 2]);
    const Eigen::Matrix3d R = Eigen::Quaterniond(m->body_quat[4 * b], m->body_quat[4 * b + 1],
                                                 m->body_quat[4 * b + 2], m->body_quat[4 * b + 3])
                                  .normalized()
                                  .toRotationMatrix();
    const Eigen::Vector3d p = motion.active() ? Eigen::Vector3d(p0 + R * motion.offset_R(t_s)) : p0;
    for (int i = 0; i < 3; ++i) d->mocap_pos[3 * layout_.tissue_mocap + i] = p[i];
  }
  d->time = t_s;
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_camlight(m, d);
  return d;
}

VideoObserver::VideoObserver(sim::MjModelShared model, const render::VideoConfig& config,
                             const std::string& output_path,
                             const std::vector<Eigen::Vector3d>& path_W, const Eigen::Vector3d& p_WR)
    : model_(model), recorder_(model.get(), config, output_path), view_(model), fps_(config.fps) {
  recorder_.setReferencePath(path_W);
  recorder_.setIncisionPoint(p_WR);
}

void VideoObserver::onStep(const run::StepSample& s) {
  // frames are due at t0 + k / fps; between them nothing is rendered, so the poses are only
  // brought up to date (or the display copy posed) when a frame is due
  if (first_t_ < 0.0) first_t_ = s.t_s;
  const double due = first_t_ + static_cast<double>(frames_due_) / fps_;
  if (s.t_s + 1e-9 < due) return;
  while (first_t_ + static_cast<double>(frames_due_) / fps_ <= s.t_s + 1e-9) ++frames_due_;
  mjData* d = s.plant ? s.plant->data() : view_.pose(*s.truth.q, s.t_s);
  recorder_.update(s.t_s, d, overlayOf(s));
}

render::OverlayState overlayOf(const run::StepSample& s) {
  // what a frame shows is the world's state (the truth), and the controller's phase
  render::OverlayState o;
  o.t_s = s.t_s;
  o.phase = control::toString(s.phase());
  o.rcm_error_m = s.truth.rcm_error_m;
  o.path_error_m = s.truth.path_error_m;
  o.p_WT = s.truth.p_WT;
  if (s.truth.clearance != nullptr && std::isfinite(s.truth.clearance->distance_m)) {
    o.has_clearance = true;
    o.clearance_m = s.truth.clearance->distance_m;
    o.clearance_a_W = s.truth.clearance->p_W_part;
    o.clearance_b_W = s.truth.clearance->p_W_body;
  }
  return o;
}

render::VideoConfig videoConfigFor(const scenario::Scenario& s) {
  render::VideoConfig v;
  v.width = s.output.width;
  v.height = s.output.height;
  v.fps = s.output.fps;
  v.side_by_side = s.output.side_by_side;
  switch (s.output.camera) {
    case scenario::CameraView::kOverview: v.camera = render::CameraSpec::named("overview"); break;
    case scenario::CameraView::kIncision: v.camera = render::CameraSpec::named("incision"); break;
    case scenario::CameraView::kFree: {
      const auto& f = s.output.free_camera;
      v.camera = render::CameraSpec::free({f.lookat.x(), f.lookat.y(), f.lookat.z()}, f.distance,
                                          f.azimuth, f.elevation);
      break;
    }
  }
  return v;
}

}  // namespace rcmsim::app
