#include "rcmsim/control/commanded_controller.hpp"

#include <stdexcept>

#include "rcmsim/control/rcm_metrics.hpp"

namespace rcmsim::control {

CommandedController::CommandedController(const ArmModel& arm, const ToolModel& tool, Path path,
                                         const Eigen::Vector3d& p_WR,
                                         const ControllerConfig& config, std::string name)
    : arm_(arm), tool_(tool), path_(std::move(path)), p_WR_nominal_(p_WR), config_(config),
      name_(std::move(name)), follower_(path_), limiter_(config.limits, config.period) {
  arm_.validate();
  tool_.validate();
  config_.validate();
  if (!p_WR_nominal_.allFinite()) {
    throw std::invalid_argument("controller: incision point p_WR is not finite");
  }
  if (config_.limits.dof() != arm_.dof) {
    throw std::invalid_argument("controller: the command limits have " +
                                std::to_string(config_.limits.dof()) + " joints, the arm " +
                                std::to_string(arm_.dof));
  }
  J_E_.setZero(6, arm_.dof);
  initial_.p_WR = p_WR_nominal_;
  initial_.command.setZero(arm_.dof);
  state_ = initial_;
}

void CommandedController::setCommand(const JointVector& qd_cmd) {
  if (qd_cmd.size() != arm_.dof) {
    throw std::invalid_argument("command: expected " + std::to_string(arm_.dof) +
                                " joint velocities, got " + std::to_string(qd_cmd.size()));
  }
  state_.command = qd_cmd;
}

void CommandedController::reset() {
  state_ = initial_;
  follower_.reset();
  limiter_.reset();
}

void CommandedController::setIncisionEstimate(const Eigen::Vector3d& p_WR,
                                              const Eigen::Vector3d& /*v_WR*/) {
  if (!p_WR.allFinite()) return;
  state_.p_WR = p_WR;
  state_.offset_W = p_WR - p_WR_nominal_;
}

double CommandedController::pathDistance(const Eigen::Vector3d& p_W) const {
  PathProjection pr;
  follower_.peek(p_W, config_.path_window_segments, config_.path_jump_distance, pr);
  return pr.distance;
}

void CommandedController::step(const JointVector& q, ControlStepResult& out) {
  out.status = ControlStatus::Ok;
  out.velocity_scale = 1.0;
  out.damping = 0.0;
  out.speed_scale = 1.0;
  out.v_t_W.setZero();
  if (q.allFinite()) {
    // what the shipped controller reports of the same joints
    forwardKinematics(arm_, q, kin_);
    flangeJacobianFlange(arm_, kin_, J_E_);
    const Eigen::Isometry3d& X_WF = kin_.X_WF;
    out.p_WT = X_WF * tool_.p_FT();
    out.a_W = X_WF.linear() * tool_.axis_F;
    out.rcm_error_m = rcmError(state_.p_WR, out.p_WT, out.a_W);
    out.tip_to_incision_m = (state_.p_WR - out.p_WT).norm();
    const Eigen::Vector3d u_W = (state_.p_WR - X_WF.translation()).normalized();
    out.e1_norm = out.a_W.cross(u_W).norm();
    if (state_.phase == Phase::Approach && out.tip_to_incision_m < config_.approach_tolerance) {
      state_.phase = Phase::Insertion;
    }
    if (state_.phase == Phase::Approach) {
      out.path_error_m = out.tip_to_incision_m;
    } else if (state_.phase == Phase::Insertion) {
      follower_.step(out.p_WT - state_.offset_W, config_.beta, config_.v_tissue,
                     config_.path_end_tolerance, config_.path_window_segments,
                     config_.path_jump_distance, path_out_);
      out.path_error_m = path_out_.projection.distance;
      out.v_t_W = path_out_.v_t_W;
      if (path_out_.at_end) state_.phase = Phase::Done;
    } else {
      out.path_error_m = pathDistance(out.p_WT - state_.offset_W);
    }
  } else {
    out.status = ControlStatus::NonFiniteInput;
  }
  out.phase = state_.phase;
  out.path_progress =
      state_.phase == Phase::Done ? 1.0 : follower_.cursor().s_max / path_.length();

  // the command, through the same last stage as the shipped methods
  out.limited = false;
  if (!state_.command.allFinite()) {
    out.qd_cmd = state_.command;  // refused by the run, which names it
  } else if (config_.limit_mode == LimitMode::Enforce) {
    out.limited = limiter_.limit(state_.command, out.qd_cmd);
  } else {
    out.qd_cmd = state_.command;
  }
  out.twist_E.noalias() = J_E_ * out.qd_cmd;
}

bool CommandedController::brake(ControlStepResult& out) { return brakeStep(limiter_, arm_.dof, out); }

}  // namespace rcmsim::control
