#include "rcmsim/sim/dynamic_plant.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "rcmsim/sim/warnings.hpp"
#include "rcmsim/sim/world_loader.hpp"

namespace rcmsim::sim {
namespace {

Eigen::Matrix3d siteRotation(const mjData* d, int site) {
  // MuJoCo stores 3x3 matrices row-major
  Eigen::Matrix3d R;
  const mjtNum* x = d->site_xmat + 9 * site;
  R << x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8];
  return R;
}

Eigen::Vector3d siteTranslation(const mjData* d, int site) {
  const mjtNum* p = d->site_xpos + 3 * site;
  return Eigen::Vector3d(p[0], p[1], p[2]);
}

}  // namespace

DynamicPlant::DynamicPlant(MjModelShared model, double control_period, Integrator integrator,
                           int contact_substeps)
    : model_(std::move(model)),
      control_period_(control_period),
      contact_substeps_(contact_substeps),
      integrator_(integrator) {
  if (!model_) throw std::invalid_argument("DynamicPlant: model is null");
  if (contact_substeps < 1 || contact_substeps > kMaxContactSubsteps) {
    throw std::invalid_argument("contact_substeps: " + std::to_string(contact_substeps) +
                                " must be in [1, " + std::to_string(kMaxContactSubsteps) + "]");
  }
  // the control period must hold an integer number of physics steps
  const double h = model_->opt.timestep;
  const double ratio = control_period / h;
  const double n = std::round(ratio);
  if (!std::isfinite(control_period) || !(control_period > 0.0) || n < 1.0 ||
      std::abs(ratio - n) > 1e-9 * n) {
    std::ostringstream os;
    os << "control_period: " << control_period << " s must be a positive integer multiple of the"
       << " physics timestep " << h << " s";
    throw std::invalid_argument(os.str());
  }
  substeps_ = static_cast<int>(n);
  fine_model_ = *model_;
  fine_model_.opt.timestep = h / contact_substeps_;
  layout_ = resolveWorldLayout(model_.get());
  if (integrator_ == Integrator::kImplicitFast) {
    implicit_fast_.emplace(model_.get());
  } else if (model_->opt.integrator != mjINT_IMPLICIT) {
    // mj_step2 follows the MJCF's integrator: MuJoCo's implicit one needs it said there
    throw WorldError("physics.integrator implicit: the world's MJCF must set <option"
                     " integrator=\"implicit\"> (it sets another integrator)");
  }
  data_ = makeData(model_.get());
  // servoLag(): each dof's arm joint (-1: not the arm's), and the kv of each arm joint's servo
  arm_index_.assign(static_cast<std::size_t>(model_->nv), -1);
  kv_.assign(static_cast<std::size_t>(layout_.dof), 0.0);
  for (int i = 0; i < layout_.dof; ++i) {
    arm_index_[static_cast<std::size_t>(layout_.arm_dof[i])] = i;
    kv_[static_cast<std::size_t>(i)] = model_->actuator_gainprm[mjNGAIN * layout_.arm_act[i]];
  }
  // the anchor's rest pose and the trocar springs, for a moving mount (setTrocarMotion)
  const mjModel* m = model_.get();
  const int tb = layout_.tissue_body;
  p_WR0_ = Eigen::Vector3d(m->body_pos[3 * tb], m->body_pos[3 * tb + 1], m->body_pos[3 * tb + 2]);
  R_WR_ = Eigen::Quaterniond(m->body_quat[4 * tb], m->body_quat[4 * tb + 1], m->body_quat[4 * tb + 2],
                             m->body_quat[4 * tb + 3])
              .normalized()
              .toRotationMatrix();
  for (int i = 0; i < 3; ++i) {
    k_trocar_[i] = m->jnt_stiffness[m->dof_jntid[layout_.trocar_dof[i]]];
    c_trocar_[i] = m->dof_damping[layout_.trocar_dof[i]];
  }
  reset();
}

void DynamicPlant::reset() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  if (layout_.initial_key >= 0) {
    mj_resetDataKeyframe(m, d, layout_.initial_key);
  } else {
    mj_resetData(m, d);
  }
  mj_forward(m, d);
  clearWarnings(d);
  f_ring_W_ = ringForceNow();
}

void DynamicPlant::reset(const control::JointVector& q) {
  if (q.size() != layout_.dof) {
    throw std::invalid_argument("dynamic plant: " + std::to_string(q.size()) + " joint angles for an arm of " +
                                std::to_string(layout_.dof) + " joints");
  }
  reset();
  for (int i = 0; i < layout_.dof; ++i) data_->qpos[layout_.arm_qpos[i]] = q[i];
  mj_forward(model_.get(), data_.get());
  clearWarnings(data_.get());
  f_ring_W_ = ringForceNow();
}

StepStatus DynamicPlant::step(const control::JointVector& qd_cmd) {
  if (qd_cmd.size() != layout_.dof) return StepStatus::kNonFinite;  // a caller's bug; no throw per step
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  if (!qd_cmd.allFinite()) return StepStatus::kNonFinite;
  // velocity servo set-points, clamped to the actuators' control range
  for (int i = 0; i < layout_.dof; ++i) {
    const int a = layout_.arm_act[i];
    double u = qd_cmd[i];
    if (m->actuator_ctrllimited[a]) {
      u = std::clamp(u, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
    }
    d->ctrl[a] = u;
  }
  // physics steps of h, each split into contact_substeps_ when it starts at the ring; the
  // ring force is their mean over the period, weighted by their length
  f_ring_W_.setZero();
  const double h = m->opt.timestep;
  for (int s = 0; s < substeps_; ++s) {
    if (contact_substeps_ > 1 && ringContactNear()) {
      const double t0 = d->time;
      const double w = 1.0 / (substeps_ * contact_substeps_);
      for (int f = 0; f < contact_substeps_; ++f) {
        physicsStep(&fine_model_);
        f_ring_W_ += w * ringForceNow();
      }
      d->time = t0 + h;  // the clock a single step of h would give, not the sum of the parts
    } else {
      physicsStep(m);
      f_ring_W_ += ringForceNow() / substeps_;
    }
  }
  // mj_step2 leaves the poses at the pre-integration state; they are refreshed on demand
  // (ensurePoses), as the next mj_step1 recomputes them anyway: most control steps read only
  // qpos and the contacts, so this saves one mj_kinematics per step
  poses_stale_ = true;
  if (!stateFinite()) return StepStatus::kNonFinite;
  if (firstWarningIndex(d) >= 0) return StepStatus::kWarning;
  return StepStatus::kOk;
}

void DynamicPlant::physicsStep(const mjModel* m) {
  // bias forces (gravity + Coriolis) cancelled on arm and trocar at the start of the step
  mjData* d = data_.get();
  mj_step1(m, d);
  for (int i = 0; i < layout_.dof; ++i) {
    const int v = layout_.arm_dof[i];
    d->qfrc_applied[v] = d->qfrc_bias[v];
  }
  for (int i = 0; i < 3; ++i) {
    const int v = layout_.trocar_dof[i];
    d->qfrc_applied[v] = d->qfrc_bias[v];
  }
  if (motion_.active()) {
    // the springs and dampers pull towards the moving anchor: -k (x - a) - c (v - da/dt)
    const Eigen::Vector3d a_R = motion_.offset_R(d->time);
    const Eigen::Vector3d ad_R = motion_.velocity_R(d->time);
    for (int i = 0; i < 3; ++i) {
      d->qfrc_applied[layout_.trocar_dof[i]] += k_trocar_[i] * a_R[i] + c_trocar_[i] * ad_R[i];
    }
    if (layout_.tissue_mocap >= 0) {
      const Eigen::Vector3d p = p_WR0_ + R_WR_ * a_R;
      for (int i = 0; i < 3; ++i) d->mocap_pos[3 * layout_.tissue_mocap + i] = p[i];
    }
  }
  if (integrator_ == Integrator::kImplicitFast) {
    implicit_fast_->step2(m, d);
  } else {
    mj_step2(m, d);
  }
}

void DynamicPlant::setBodyWrench(int body, const Eigen::Matrix<double, 6, 1>& f_W) {
  const mjModel* m = model_.get();
  if (body <= 0 || body >= m->nbody) {
    throw std::invalid_argument("dynamic plant: body id " + std::to_string(body) +
                                " out of range (1.." + std::to_string(m->nbody - 1) + ")");
  }
  if (!f_W.allFinite()) throw std::invalid_argument("dynamic plant: non-finite body wrench");
  mju_zero(data_->xfrc_applied, 6 * m->nbody);
  for (int i = 0; i < 6; ++i) data_->xfrc_applied[6 * body + i] = f_W[i];
}

std::array<double, 5> DynamicPlant::trocarJoints() const {
  const mjData* d = data_.get();
  return {d->qpos[layout_.trocar_qpos[0]], d->qpos[layout_.trocar_qpos[1]],
          d->qpos[layout_.trocar_qpos[2]], d->qpos[layout_.trocar_tilt_qpos[0]],
          d->qpos[layout_.trocar_tilt_qpos[1]]};
}

void DynamicPlant::servoLag(control::JointMatrix& S) const {
  // M's sparse rows (MuJoCo's layout, as mj_fullM reads it): dof i holds M(i, j) for j = i and
  // each ancestor of i in turn; only the arm's dofs enter S
  const mjModel* m = model_.get();
  const int n = layout_.dof;
  S.setZero(n, n);
  for (int i = 0; i < n; ++i) {
    const int vi = layout_.arm_dof[i];
    int adr = m->dof_Madr[vi];
    for (int v = vi; v >= 0; v = m->dof_parentid[v], ++adr) {
      const int j = arm_index_[static_cast<std::size_t>(v)];
      if (j < 0) continue;
      const double M_ij = data_->qM[adr];
      S(i, j) = M_ij / kv_[static_cast<std::size_t>(i)];
      S(j, i) = M_ij / kv_[static_cast<std::size_t>(j)];
    }
  }
}

control::JointVector DynamicPlant::q() const {
  control::JointVector q(layout_.dof);
  for (int i = 0; i < layout_.dof; ++i) q[i] = data_->qpos[layout_.arm_qpos[i]];
  return q;
}

control::JointVector DynamicPlant::qd() const {
  control::JointVector qd(layout_.dof);
  for (int i = 0; i < layout_.dof; ++i) qd[i] = data_->qvel[layout_.arm_dof[i]];
  return qd;
}

Eigen::Isometry3d DynamicPlant::X_WF() const {
  ensurePoses();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = siteRotation(data_.get(), layout_.flange_site);
  X.translation() = siteTranslation(data_.get(), layout_.flange_site);
  return X;
}

Eigen::Vector3d DynamicPlant::p_WT() const {
  ensurePoses();
  return siteTranslation(data_.get(), layout_.tool_tip_site);
}

Eigen::Vector3d DynamicPlant::toolAxisWorld() const {
  ensurePoses();
  return siteRotation(data_.get(), layout_.flange_site).col(2);
}

Eigen::Vector3d DynamicPlant::trocarDisplacementWorld() const {
  // slide coordinates are the displacement in the trocar frame R; the body quat is R_WR
  const mjtNum* q = model_->body_quat + 4 * layout_.trocar_body;
  const Eigen::Quaterniond q_WR(q[0], q[1], q[2], q[3]);
  const Eigen::Vector3d p_R(data_->qpos[layout_.trocar_qpos[0]],
                            data_->qpos[layout_.trocar_qpos[1]],
                            data_->qpos[layout_.trocar_qpos[2]]);
  if (motion_.active()) {
    // from the moving anchor: the springs' stretch
    return q_WR.normalized() * (p_R - motion_.offset_R(data_->time));
  }
  return q_WR.normalized() * p_R;
}

void DynamicPlant::ensurePoses() const {
  if (!poses_stale_) return;
  mj_kinematics(model_.get(), data_.get());
  poses_stale_ = false;
}

Eigen::Vector3d DynamicPlant::p_WTrocar() const {
  ensurePoses();
  return siteTranslation(data_.get(), layout_.trocar_site);
}

Eigen::Vector3d DynamicPlant::trocarCentreWorld() const {
  const Eigen::Vector3d p_R(data_->qpos[layout_.trocar_qpos[0]], data_->qpos[layout_.trocar_qpos[1]],
                            data_->qpos[layout_.trocar_qpos[2]]);
  return p_WR0_ + R_WR_ * p_R;
}

Eigen::Vector3d DynamicPlant::p_WIncisionNow() const {
  if (!motion_.active()) return p_WR0_;
  return p_WR0_ + R_WR_ * motion_.offset_R(data_->time);
}

Eigen::Vector3d DynamicPlant::p_WIncision() const {
  return siteTranslation(data_.get(), layout_.incision_site);
}

Eigen::Vector3d DynamicPlant::ringForceNow() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.efc_address < 0) continue;
    double sign = 0.0;  // the contact force acts on geom2, its reaction on geom1
    if (c.geom1 == layout_.tool_geom && layout_.isRingGeom(c.geom2)) sign = 1.0;
    if (c.geom2 == layout_.tool_geom && layout_.isRingGeom(c.geom1)) sign = -1.0;
    if (sign == 0.0) continue;
    mjtNum f_C[6];
    mj_contactForce(m, d, i, f_C);
    // contact frame rows: normal, tangent 1, tangent 2 (in the world)
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_CW(c.frame);
    f_W += sign * (R_CW.transpose() * Eigen::Vector3d(f_C[0], f_C[1], f_C[2]));
  }
  return f_W;
}

bool DynamicPlant::ringContactNear() const {
  const mjData* d = data_.get();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if ((c.geom1 == layout_.tool_geom && layout_.isRingGeom(c.geom2)) ||
        (c.geom2 == layout_.tool_geom && layout_.isRingGeom(c.geom1))) {
      return true;
    }
  }
  return false;
}

int DynamicPlant::trocarContactCount() const {
  int n = 0;
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    if (c.efc_address < 0) continue;
    if ((c.geom1 == layout_.tool_geom && layout_.isRingGeom(c.geom2)) ||
        (c.geom2 == layout_.tool_geom && layout_.isRingGeom(c.geom1))) {
      ++n;
    }
  }
  return n;
}

std::string DynamicPlant::firstWarning() const { return sim::firstWarning(data_.get()); }

bool DynamicPlant::stateFinite() const {
  const mjModel* m = model_.get();
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(data_->qpos[i])) return false;
  }
  for (int i = 0; i < m->nv; ++i) {
    if (!std::isfinite(data_->qvel[i])) return false;
  }
  return true;
}

}  // namespace rcmsim::sim
