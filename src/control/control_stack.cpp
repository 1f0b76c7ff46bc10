#include "rcmsim/control/control_stack.hpp"

#include <cmath>
#include <stdexcept>

#include "rcmsim/control/approach_task.hpp"
#include "rcmsim/control/insertion_task.hpp"
#include "rcmsim/control/rcm_metrics.hpp"

namespace rcmsim::control {

const char* toString(Phase phase) {
  switch (phase) {
    case Phase::Approach: return "approach";
    case Phase::Insertion: return "insertion";
    case Phase::Done: return "done";
  }
  return "unknown";
}

const char* toString(ControlStatus status) {
  switch (status) {
    case ControlStatus::Ok: return "ok";
    case ControlStatus::TipAtIncision: return "tip_at_incision";
    case ControlStatus::TipBesideAxis: return "tip_beside_axis";
    case ControlStatus::MisalignmentTooLarge: return "misalignment_too_large";
    case ControlStatus::ToolPointsAway: return "tool_points_away";
    case ControlStatus::FlangeAtIncision: return "flange_at_incision";
    case ControlStatus::NonFiniteInput: return "non_finite_input";
    case ControlStatus::NumericalFailure: return "numerical_failure";
  }
  return "unknown";
}

ControlStack::ControlStack(const ArmModel& arm, const ToolModel& tool, Path path,
                           const Eigen::Vector3d& p_WR, const ControllerConfig& config)
    : arm_(arm), tool_(tool), path_(std::move(path)), p_WR_(p_WR), config_(config),
      follower_(path_) {
  arm_.validate();
  tool_.validate();
  config_.validate();
  if (!p_WR_.allFinite()) throw std::invalid_argument("controller: incision point p_WR is not finite");
  entry_W_ = (path_.point(1) - path_.point(0)).normalized();
  mapping_.method = config_.null_space == NullSpaceMethod::Svd ? JointMappingMethod::Svd
                                                                : JointMappingMethod::Ldlt;
  mapping_.max_damping = config_.dls_max_damping;
  mapping_.sigma_threshold = config_.dls_sigma_threshold;
  mapping_.joint_limit_gain = config_.joint_limit_gain;
}

void ControlStack::reset() {
  phase_ = Phase::Approach;
  follower_.reset();
}

void ControlStack::hold(ControlStatus status, ControlStepResult& out) {
  out.qd_cmd.setZero();
  out.twist_E.setZero();
  out.v_t_W.setZero();
  out.velocity_scale = 1.0;
  out.damping = 0.0;
  out.status = status;
}

void ControlStack::step(const JointVector& q, ControlStepResult& out) {
  out.phase = phase_;
  out.path_progress = (phase_ == Phase::Done) ? 1.0 : follower_.cursor().s_max / path_.length();
  if (!q.allFinite()) {
    hold(ControlStatus::NonFiniteInput, out);
    return;
  }

  // geometry in the flange frame E
  forwardKinematics(arm_, q, kin_);
  const Eigen::Isometry3d& X_WF = kin_.X_WF;
  const Eigen::Matrix3d R_EW = X_WF.linear().transpose();
  const Eigen::Vector3d& a_E = tool_.axis_F;
  const Eigen::Vector3d ET_E = tool_.p_FT();
  const Eigen::Vector3d ER_E = R_EW * (p_WR_ - X_WF.translation());
  const Eigen::Vector3d TR_E = ER_E - ET_E;
  out.p_WT = X_WF * ET_E;
  const Eigen::Vector3d a_W = X_WF.linear() * a_E;
  out.rcm_error_m = rcmError(p_WR_, out.p_WT, a_W);
  out.tip_to_incision_m = TR_E.norm();
  if (phase_ == Phase::Insertion) {
    out.path_error_m = path_out_.projection.distance;  // last projection, until this step's
  } else if (phase_ == Phase::Approach) {
    // the tip is not on the path yet: its distance to the path's start, the incision point
    out.path_error_m = out.tip_to_incision_m;
  } else {
    // outside the insertion the follower does not project; look without moving it
    PathProjection pr;
    follower_.peek(out.p_WT, config_.path_window_segments, config_.path_jump_distance, pr);
    out.path_error_m = pr.distance;
  }

  // guards on the alignment geometry
  const double dist_ER = ER_E.norm();
  if (!(dist_ER > 1e-9)) {
    out.e1_norm = 0.0;
    hold(ControlStatus::FlangeAtIncision, out);
    return;
  }
  const double cos_au = a_E.dot(ER_E) / dist_ER;
  out.e1_norm = a_E.cross(ER_E / dist_ER).norm();
  if (cos_au < 0.0) {
    hold(ControlStatus::ToolPointsAway, out);
    return;
  }
  if (cos_au < std::cos(config_.max_misalignment)) {
    hold(ControlStatus::MisalignmentTooLarge, out);
    return;
  }

  // first task: alignment
  AlignmentTask::compute(ER_E, a_E, config_.lambda, config_.null_space, config_.svd_rank_tolerance,
                         align_);

  // phase logic and second task
  ControlStatus status = ControlStatus::Ok;
  Twist tau2 = Twist::Zero();
  out.v_t_W.setZero();
  if (phase_ == Phase::Approach && out.tip_to_incision_m < config_.approach_tolerance) {
    phase_ = Phase::Insertion;
  }
  if (phase_ == Phase::Approach) {
    tau2 = ApproachTask::twist(TR_E, config_.approach_gain);
    if (config_.entry_alignment_gain > 0.0) {
      tau2 += ApproachTask::entryAlignmentTwist(a_E, R_EW * entry_W_, ER_E,
                                                config_.entry_alignment_gain);
    }
  } else if (phase_ == Phase::Insertion) {
    follower_.step(out.p_WT, config_.beta, config_.v_tissue, config_.path_end_tolerance,
                   config_.path_window_segments, config_.path_jump_distance, path_out_);
    out.path_error_m = path_out_.projection.distance;
    if (path_out_.at_end) {
      phase_ = Phase::Done;
    } else {
      out.v_t_W = path_out_.v_t_W;
      const Eigen::Vector3d v_t_E = R_EW * path_out_.v_t_W;
      InsertionStatus ins = InsertionStatus::Ok;
      tau2 = InsertionTask::twist(v_t_E, TR_E, ET_E, a_E, config_.min_insertion_depth,
                                  config_.min_axial_cosine, ins);
      if (ins == InsertionStatus::TipAtIncision) status = ControlStatus::TipAtIncision;
      if (ins == InsertionStatus::TipBesideAxis) status = ControlStatus::TipBesideAxis;
      if (ins == InsertionStatus::NonFinite) status = ControlStatus::NumericalFailure;
    }
  }
  out.phase = phase_;
  if (phase_ == Phase::Insertion) out.path_progress = path_out_.progress;
  if (phase_ == Phase::Done) out.path_progress = 1.0;

  // eq (34): tau = tau1 + N tau2
  out.twist_E = align_.tau1;
  out.twist_E.noalias() += align_.N * tau2;
  if (!out.twist_E.allFinite()) {
    hold(ControlStatus::NumericalFailure, out);
    return;
  }

  // joint mapping
  flangeJacobianFlange(arm_, kin_, J_E_);
  const JointMappingResult m = JointMapping::map(arm_, J_E_, out.twist_E, q, mapping_, out.qd_cmd);
  if (!m.finite) {
    hold(ControlStatus::NumericalFailure, out);
    return;
  }
  out.velocity_scale = m.scale;
  out.damping = m.damping;
  out.twist_E *= m.scale;  // the twist actually commanded
  out.status = status;
}

}  // namespace rcmsim::control
