#include "rcmsim/control/control_stack.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rcmsim/control/approach_task.hpp"
#include "rcmsim/control/insertion_task.hpp"
#include "rcmsim/control/rcm_metrics.hpp"

namespace rcmsim::control {

ControlStack::ControlStack(const ArmModel& arm, const ToolModel& tool, Path path,
                           const Eigen::Vector3d& p_WR, const ControllerConfig& config,
                           std::unique_ptr<InsertionLaw> law)
    : arm_(arm), tool_(tool), path_(std::move(path)), p_WR_nominal_(p_WR), config_(config),
      law_(std::move(law)), follower_(path_), limiter_(config.limits, config.period),
      lead_limiter_(leadLimits(config), config.period), corner_(path_),
      clearance_task_(config.limits, config.period) {
  arm_.validate();
  tool_.validate();
  config_.validate();
  if (!p_WR_nominal_.allFinite()) {
    throw std::invalid_argument("controller: incision point p_WR is not finite");
  }
  entry_W_ = (path_.point(1) - path_.point(0)).normalized();
  if (!law_) law_ = makeInsertionLaw(config_);
  beta_path_ = law_->returnGain(config_);
  geometry_.alignment = &align_;
  geometry_.config = &config_;
  mapping_.method = config_.null_space == NullSpaceMethod::Svd ? JointMappingMethod::Svd
                                                                : JointMappingMethod::Ldlt;
  mapping_.max_damping = config_.dls_max_damping;
  mapping_.sigma_threshold = config_.dls_sigma_threshold;
  mapping_.joint_limit_gain = config_.joint_limit_gain;
  if (config_.limits.dof() != arm_.dof) {
    throw std::invalid_argument("controller: the command limits have " +
                                std::to_string(config_.limits.dof()) + " joints, the arm " +
                                std::to_string(arm_.dof));
  }
  M_W_.setZero(arm_.dof, 3);
  J_E_.setZero(6, arm_.dof);
  initial_.p_WR = p_WR_nominal_;
  initial_.handover.setZero(arm_.dof);
  state_ = initial_;
}

void ControlStack::reset() {
  // every piece of state back to what the constructor left: a reset stack is a new one
  state_ = initial_;
  follower_.reset();
  limiter_.reset();
  lead_limiter_.reset();
  scaling_.reset();
  handover_scale_.reset();
  corner_.reset();
  clearance_task_.reset();
  clearance_ = ClearanceReading{};
  law_->reset();
}

void ControlStack::setIncisionEstimate(const Eigen::Vector3d& p_WR, const Eigen::Vector3d& v_WR) {
  if (!p_WR.allFinite() || !v_WR.allFinite()) return;
  state_.p_WR = p_WR;
  state_.v_WR = v_WR;
  state_.offset_W = state_.p_WR - p_WR_nominal_;
}

double ControlStack::leadScale(const JointVector& plan, const JointVector& lead,
                               const JointVector& v_prev, const JointVector& a_prev,
                               const CommandLimits& limits, double dt, double fraction,
                               double alpha_prev) {
  // per joint, acceleration and jerk are affine in alpha: f(alpha) = f0 + alpha s, |f| <= B,
  // an interval of alpha; the lead is the largest alpha <= 1 in all of them
  double lo = 0.0, hi = 1.0;
  const auto bound = [&lo, &hi](double f0, double s, double b) {
    if (s == 0.0) return;
    const double x = (-b - f0) / s, y = (b - f0) / s;
    lo = std::max(lo, std::min(x, y));
    hi = std::min(hi, std::max(x, y));
  };
  for (int i = 0; i < plan.size(); ++i) {
    const double acc0 = (plan[i] - v_prev[i]) / dt;
    bound(acc0, lead[i] / dt, fraction * limits.acceleration[i]);
    bound((acc0 - a_prev[i]) / dt, lead[i] / (dt * dt), fraction * limits.jerk[i]);
  }
  // no alpha keeps every joint inside: alpha_prev (the smoothest; the net acts), or -1 to say so
  if (!(lo <= hi)) return alpha_prev < 0.0 ? -1.0 : std::min(alpha_prev, 1.0);
  return hi;
}

CommandLimits ControlStack::leadLimits(const ControllerConfig& c) {
  // the plan keeps within limit_margin of the acceleration and jerk limits; the lead takes
  // 0.8 of what that leaves, and a twentieth of the velocity limits
  CommandLimits l = c.limits;
  const double share = 0.8 * (1.0 - c.limit_margin);
  l.velocity *= 0.05;
  l.acceleration *= share > 0.0 ? share : 1e-9;
  l.jerk *= share > 0.0 ? share : 1e-9;
  return l;
}

void ControlStack::setServoLag(const JointMatrix& S) {
  if (S.rows() != arm_.dof || S.cols() != arm_.dof || !S.allFinite()) return;
  servo_lag_ = S;
  has_servo_lag_ = true;
}

double ControlStack::pathDistance(const Eigen::Vector3d& p_W) const {
  PathProjection pr;
  follower_.peek(p_W, config_.path_window_segments, config_.path_jump_distance, pr);
  return pr.distance;
}

void ControlStack::hold(ControlStatus status, ControlStepResult& out) {
  out.qd_cmd.setZero(arm_.dof);
  out.twist_E.setZero();
  out.v_t_W.setZero();
  out.velocity_scale = 1.0;
  out.damping = 0.0;
  out.status = status;
  out.limited = false;
  out.speed_scale = enforce() ? 0.0 : 1.0;
  if (enforce()) {
    // the secondary task restarts from rest; the net brings the arm to a stop within the limits
    scaling_.reset();
    handover_scale_.reset();
    out.limited = limiter_.limit(out.qd_cmd, out.qd_cmd);
  }
}

bool ControlStack::brake(ControlStepResult& out) { return brakeStep(limiter_, arm_.dof, out); }

ScaleRateBounds ControlStack::secondaryRateBounds(const JointVector& g) const {
  ScaleRateBounds rb = scaleRateBounds(g, config_.limits, config_.limit_margin);
  // the path's speed changes no faster than the RCM loop corrects: from rest to full speed in
  // no less than speed_ramp_time_constants alignment time constants (1/lambda)
  if (state_.phase != Phase::Approach) {
    rb.rate = std::min(rb.rate, config_.lambda / config_.speed_ramp_time_constants);
  }
  return rb;
}

double ControlStack::cornerTarget(const PathProjection& pr, const JointVector& g, double& w_next) {
  const CommandLimits& lim = config_.limits;
  const double m = config_.limit_margin;
  const double dt = config_.period;
  const double v = config_.v_tissue;
  const ScaleRateBounds rb = secondaryRateBounds(g);
  w_next = 0.0;
  if (!std::isfinite(rb.rate)) return 1.0;
  const double sigma = scaling_.sigma();
  // distance covered while the braking itself ramps up at the jerk bound
  const double lag = sigma * v * (std::isfinite(rb.accel) ? rb.rate / rb.accel : 0.0);
  // the plan brakes at half the rate the tracker may use, so that the tracker can catch up
  // with the profile it follows
  const double r_plan = 0.5 * rb.rate;
  const double horizon = v / (2.0 * r_plan) + lag;  // from full speed to rest
  // u (s) of a jump dg of the scaled joint velocities (docs: CornerPlan)
  // The turn's acceleration and the onset of sigma's own change after it add up in the same
  // joints: the turn gets kCornerShare of the margin, so that the two stay inside the limits
  constexpr double kCornerShare = 0.6;
  const double m_turn = kCornerShare * m;
  auto spreadTime = [&](const JointVector& dg) {
    double u = 0.0;
    for (int i = 0; i < dg.size(); ++i) {
      const double d = std::abs(dg[i]);
      u = std::max(u, d / (m_turn * lim.acceleration[i]));
      u = std::max(u, d / (m_turn * lim.jerk[i] * dt));
    }
    return u;
  };
  double target = 1.0;
  // inside an open window: keep the speed the window was opened with
  if (corner_.windowVertex() != CornerPlan::kNone) target = std::min(target, sigma);
  const std::size_t n = path_.size();
  const double end_s = path_.length() - config_.path_end_tolerance;
  JointVector g_prev = M_W_ * (v * path_.tangent(pr.segment));
  constexpr int kMaxVertices = 32;
  int count = 0;
  for (std::size_t j = pr.segment + 1; j < n && count < kMaxVertices; ++j, ++count) {
    double D, sigma_c;
    if (j + 1 == n) {
      // the path's end: the tangential command drops to zero in one step
      const double u = spreadTime(g_prev);
      sigma_c = u > dt ? dt / u : 1.0;
      D = end_s - pr.s;
      if (j == pr.segment + 1) w_next = 0.0;
    } else {
      const Eigen::Vector3d& K1 = path_.tangent(j - 1);
      const Eigen::Vector3d& K2 = path_.tangent(j);
      const JointVector g_next = M_W_ * (v * K2);
      const double u = spreadTime(g_next - g_prev);
      sigma_c = CornerPlan::cornerScale(u, v, (K2 - K1).norm(), config_.corner_tolerance,
                                        corner_.maxWindow(j));
      D = path_.arcLengthAt(j) - pr.s - CornerPlan::windowHalfLength(sigma_c, u, v);
      // the window is sized for the planned speed; arriving faster, the LP bound slows the tip
      // a turn that fits in one period needs no window: the one-step jump is admissible
      if (j == pr.segment + 1) {
        w_next = sigma_c * u > dt ? CornerPlan::windowHalfLength(sigma_c, u, v) : 0.0;
      }
      g_prev = g_next;
    }
    target = std::min(target, CornerPlan::brakingTarget(sigma_c, D - lag, r_plan, v));
    if (D - lag > horizon) break;
  }
  return target;
}

void ControlStack::limitedTwist(ControlStepResult& out) const {
  // the safety net changed the joints one by one: report the twist they make
  out.twist_E.noalias() = J_E_ * out.qd_cmd;
}

void ControlStack::commandScaled(const JointVector& f_task, const JointVector& g, double target,
                                 ControlStepResult& out) {
  const double dt = config_.period;
  // a phase switch does not stop the secondary motion in one step: what the new phase's first
  // command leaves out of the last one (the approach's motion, the path's last tangential and
  // return-to-path terms) fades out at the limits
  if (state_.start_handover) {
    state_.start_handover = false;
    state_.handover = limiter_.lastCommand() - f_task;
    handover_scale_.hold(1.0);
  }
  JointVector f = f_task;
  if (handover_scale_.sigma() > 0.0) {
    const ScaleRateBounds hb = scaleRateBounds(state_.handover, config_.limits, config_.limit_margin);
    f.noalias() += handover_scale_.update(0.0, hb, dt) * state_.handover;
  }
  const ScaleRateBounds rb = secondaryRateBounds(g);
  double sigma = scaling_.update(target, rb, dt);
  // the feedback's own change of f and g: keep the step inside the limits if a sigma can
  double lo = 0.0, hi = 1.0;
  // with the servo lead, the plan's own last step: the lead rides on the plan
  const bool lead = config_.servo_lead && has_servo_lag_ && state_.has_plan_prev;
  scaleInterval(f, g, lead ? state_.plan_prev : limiter_.lastCommand(),
                lead ? state_.plan_acc : limiter_.lastAcceleration(), config_.limits, dt, 0.9, lo,
                hi);
  lo = std::max(lo, 0.0);
  hi = std::min(hi, 1.0);
  if (lo <= hi) {
    const double clamped = std::clamp(sigma, lo, hi);
    if (clamped != sigma) {
      sigma = clamped;
      scaling_.override(sigma, dt);
    }
  }
  out.speed_scale = sigma;
  out.qd_cmd = f + sigma * g;
  out.velocity_scale = uniformVelocityScale(arm_, out.qd_cmd);
  out.qd_cmd *= out.velocity_scale;
  if (config_.servo_lead && has_servo_lag_) {
    // the servos lag the plan by S qdd: command it early by as much
    if (state_.has_plan_prev) {
      // the plan's acceleration by its last step, low-passed over kServoLeadFilterPeriods
      // periods: a backward difference carries the feedback's step-to-step changes
      const JointVector raw = servo_lag_ * ((out.qd_cmd - state_.plan_prev) / dt);
      lead_ += (1.0 / (kServoLeadFilterPeriods + 1.0)) * (raw - lead_);
    } else {
      lead_.setZero(arm_.dof);
    }
    lead_limiter_.limit(lead_, lead_);
    // scaled as a whole (its direction is the coupled inertia's) to keep the command within
    // 0.9 of the limits where it can, else within them (the plan alone is near them)
    const double alpha_in = leadScale(out.qd_cmd, lead_, limiter_.lastCommand(),
                                      limiter_.lastAcceleration(), config_.limits, dt, 0.9, -1.0);
    state_.lead_scale = alpha_in >= 0.0
                            ? alpha_in
                            : leadScale(out.qd_cmd, lead_, limiter_.lastCommand(),
                                        limiter_.lastAcceleration(), config_.limits, dt, 1.0,
                                        state_.lead_scale);
    lead_ *= state_.lead_scale;
    state_.plan_acc = state_.has_plan_prev ? JointVector((out.qd_cmd - state_.plan_prev) / dt)
                                           : JointVector(JointVector::Zero(arm_.dof));
    state_.plan_prev = out.qd_cmd;
    state_.has_plan_prev = true;
    out.qd_cmd += lead_;
  }
  out.limited = limiter_.limit(out.qd_cmd, out.qd_cmd);
  if (out.limited) limitedTwist(out);
}


bool ControlStack::measure(const JointVector& q, ControlStepResult& out) {
  out.phase = state_.phase;
  out.path_progress =
      (state_.phase == Phase::Done) ? 1.0 : follower_.cursor().s_max / path_.length();
  if (!q.allFinite()) {
    hold(ControlStatus::NonFiniteInput, out);
    return false;
  }

  // geometry in the flange frame E
  forwardKinematics(arm_, q, kin_);
  const Eigen::Isometry3d& X_WF = kin_.X_WF;
  InsertionGeometry& g = geometry_;
  g.R_EW = X_WF.linear().transpose();
  g.a_E = tool_.axis_F;
  g.ET_E = tool_.p_FT();
  g.ER_E = g.R_EW * (state_.p_WR - X_WF.translation());
  g.TR_E = g.ER_E - g.ET_E;
  out.p_WT = X_WF * g.ET_E;
  out.a_W = X_WF.linear() * g.a_E;
  out.rcm_error_m = rcmError(state_.p_WR, out.p_WT, out.a_W);
  out.tip_to_incision_m = g.TR_E.norm();
  g.tip_to_incision_m = out.tip_to_incision_m;
  if (state_.phase == Phase::Insertion) {
    out.path_error_m = state_.path_out.projection.distance;  // last projection, until this step's
  } else if (state_.phase == Phase::Approach) {
    // the tip is not on the path yet: its distance to the path's start, the incision point
    out.path_error_m = out.tip_to_incision_m;
  } else {
    // outside the insertion the follower does not project; look without moving it
    PathProjection pr;
    follower_.peek(out.p_WT - state_.offset_W, config_.path_window_segments,
                   config_.path_jump_distance, pr);
    out.path_error_m = pr.distance;
  }

  // guards on the alignment geometry
  const double dist_ER = g.ER_E.norm();
  if (!(dist_ER > 1e-9)) {
    out.e1_norm = 0.0;
    hold(ControlStatus::FlangeAtIncision, out);
    return false;
  }
  const double cos_au = g.a_E.dot(g.ER_E) / dist_ER;
  out.e1_norm = g.a_E.cross(g.ER_E / dist_ER).norm();
  if (cos_au < 0.0) {
    hold(ControlStatus::ToolPointsAway, out);
    return false;
  }
  if (cos_au < std::cos(config_.max_misalignment)) {
    hold(ControlStatus::MisalignmentTooLarge, out);
    return false;
  }

  // first task: alignment
  AlignmentTask::compute(g.ER_E, g.a_E, config_.lambda, config_.null_space,
                         config_.svd_rank_tolerance, align_);
  return true;
}

ControlStack::SecondTask ControlStack::secondTask(ControlStepResult& out) {
  const InsertionGeometry& g = geometry_;
  SecondTask task;
  out.v_t_W.setZero();
  out.limited = false;
  out.speed_scale = 1.0;
  if (state_.phase == Phase::Approach && out.tip_to_incision_m < config_.approach_tolerance) {
    state_.phase = Phase::Insertion;
    scaling_.reset();  // the path starts from rest
    state_.start_handover = enforce();
    law_->start(geometry_);
  }
  // report mode: a law that gives its own twist (the paper's eq (34)) instead of tau_f + T_W v_t
  task.report_twist = !enforce() && state_.phase != Phase::Approach && law_->hasReportTwist();
  if (state_.phase == Phase::Approach) {
    task.tau2 = ApproachTask::twist(g.TR_E, config_.approach_gain);
    if (config_.entry_alignment_gain > 0.0) {
      task.tau2 += ApproachTask::entryAlignmentTwist(g.a_E, g.R_EW * entry_W_, g.ER_E,
                                                     config_.entry_alignment_gain);
    }
  } else if (state_.phase == Phase::Insertion) {
    follower_.step(out.p_WT - state_.offset_W, beta_path_, config_.v_tissue,
                   config_.path_end_tolerance, config_.path_window_segments,
                   config_.path_jump_distance, state_.path_out);
    out.path_error_m = state_.path_out.projection.distance;
    if (state_.path_out.at_end) {
      state_.phase = Phase::Done;
      state_.start_handover = enforce();  // the path's last command fades out too
    } else {
      out.v_t_W = state_.path_out.v_t_W;
      if (enforce()) {
        task.insertion_twist = true;
        task.v_fixed_W = beta_path_ * state_.path_out.projection.d_W;
        if (config_.path_lever_max > 0.0 && config_.method == ControlMethod::TaskPriority) {
          // near the pivot a lateral tip correction needs the flange to move |ER|/|TR| times as
          // far: every error of the tip's position (sensor noise) is amplified so. The lateral
          // gain falls as |TR| where that lever exceeds path_lever_max; the axial part, which
          // the tool gives by sliding, keeps its gain
          const double s = std::min(1.0, config_.path_lever_max * out.tip_to_incision_m /
                                             std::max(g.ER_E.norm(), 1e-9));
          const Eigen::Vector3d axial = out.a_W * out.a_W.dot(task.v_fixed_W);
          task.v_fixed_W = axial + s * (task.v_fixed_W - axial);
        }
        // turned at vertices by the enforce command
        task.v_dir_W = state_.path_out.alpha * state_.path_out.projection.K_s;
      } else if (!task.report_twist) {
        task.insertion_twist = true;  // tau = tau_f + T_W v_t
      } else {
        task.v_t_E = g.R_EW * state_.path_out.v_t_W;
        task.tip_moves = true;
      }
    }
  }
  out.phase = state_.phase;
  if (state_.phase == Phase::Insertion) out.path_progress = state_.path_out.progress;
  if (state_.phase == Phase::Done) out.path_progress = 1.0;
  return task;
}

ControlStatus ControlStack::statusOf(InsertionStatus ins) {
  if (ins == InsertionStatus::TipAtIncision) return ControlStatus::TipAtIncision;
  if (ins == InsertionStatus::TipBesideAxis) return ControlStatus::TipBesideAxis;
  if (ins == InsertionStatus::NonFinite) return ControlStatus::NumericalFailure;
  return ControlStatus::Ok;
}

void ControlStack::step(const JointVector& q, ControlStepResult& out) {
  if (!measure(q, out)) return;
  SecondTask task = secondTask(out);
  flangeJacobianFlange(arm_, kin_, J_E_);
  // a moving incision estimate: the whole tool translates with it
  task.feed_forward = !state_.v_WR.isZero(0.0);
  if (task.feed_forward) task.ff_E.head<3>() = geometry_.R_EW * state_.v_WR;
  task.use_law = state_.phase != Phase::Approach && !task.report_twist;
  if (task.use_law) {
    geometry_.need_tip_map = task.insertion_twist;
    law_->compute(geometry_, state_.law_out);
    task.ins = state_.law_out.status;
  }
  if (enforce()) {
    commandEnforced(q, task, out);
  } else {
    commandReport(q, task, out);
  }
}

void ControlStack::commandReport(const JointVector& q, SecondTask& task, ControlStepResult& out) {
  // the unlimited controller: tau = tau1 + N tau2 in the approach, the law's tau_f + T_W v_t
  // (or its own report twist) after it, then the joint mapping
  if (task.report_twist) {
    law_->reportTwist(geometry_, task.tip_moves ? &task.v_t_E : nullptr, out.twist_E, task.ins);
  } else if (task.use_law) {
    out.twist_E = state_.law_out.tau_f;
    if (task.insertion_twist) out.twist_E.noalias() += state_.law_out.T_W * out.v_t_W;
  } else {
    out.twist_E = align_.tau1;
    out.twist_E.noalias() += align_.N * task.tau2;
  }
  const ControlStatus status = statusOf(task.ins);
  if (task.feed_forward) out.twist_E += task.ff_E;
  if (!out.twist_E.allFinite()) {
    hold(ControlStatus::NumericalFailure, out);
    return;
  }
  const JointMappingResult m = JointMapping::map(arm_, J_E_, out.twist_E, q, mapping_, out.qd_cmd);
  if (!m.finite) {
    hold(ControlStatus::NumericalFailure, out);
    return;
  }
  out.velocity_scale = m.scale;
  out.damping = m.damping;
  out.twist_E *= m.scale;  // the twist actually commanded
  out.status = status;
  if (state_.phase != Phase::Approach) law_->advance(out.v_t_W, m.scale, config_.period);
}

void ControlStack::approachTerms(const SecondTask& task, JointVector& f, JointVector& g,
                                 ControlStepResult& out) {
  // the whole twist, capped in tip and angular speed, ramped from rest by sigma
  Twist tau = align_.tau1;
  tau.noalias() += align_.N * task.tau2;
  const double w_norm = tau.tail<3>().norm();
  const double v_tip = (tau.head<3>() + tau.tail<3>().cross(geometry_.ET_E)).norm();
  double cap = 1.0;
  if (v_tip > config_.max_tip_speed) cap = std::min(cap, config_.max_tip_speed / v_tip);
  if (w_norm > config_.max_tool_angular_speed) {
    cap = std::min(cap, config_.max_tool_angular_speed / w_norm);
  }
  tau *= cap;
  inverse_.apply(tau, g);
  g += inverse_.selfMotion();
  f.setZero();
  out.twist_E = tau;
}

double ControlStack::insertionTerms(SecondTask& task, JointVector& f, JointVector& g,
                                    ControlStepResult& out) {
  // Insertion or Done: the law's own part (the alignment) and the self-motion are never scaled
  inverse_.apply(state_.law_out.tau_f, f);
  f += inverse_.selfMotion();
  g.setZero();
  out.twist_E = state_.law_out.tau_f;
  if (!task.insertion_twist) return 1.0;
  // M_W: world tip velocity -> joint velocity through the law's tip map and J#
  task.NT = state_.law_out.T_W;  // world tip velocity -> flange twist
  for (int c = 0; c < 3; ++c) {
    JointVector col;
    inverse_.apply(task.NT.col(c), col);
    M_W_.col(c) = col;
  }
  task.status = statusOf(task.ins);
  f.noalias() += M_W_ * task.v_fixed_W;
  // the vertices ahead: the speed target and the turn of the tangential velocity
  double w_next = 0.0;
  const JointVector g_seg = M_W_ * task.v_dir_W;
  const double target = cornerTarget(state_.path_out.projection, g_seg, w_next);
  const Eigen::Vector3d K = corner_.direction(state_.path_out.projection, w_next);
  task.v_dir_W = state_.path_out.alpha * K;
  g.noalias() = M_W_ * task.v_dir_W;
  out.v_t_W = task.v_fixed_W + task.v_dir_W;  // at sigma = 1; scaled below
  return target;
}

void ControlStack::commandEnforced(const JointVector& q, SecondTask& task,
                                   ControlStepResult& out) {
  // qd = f + sigma g, f the part that is never scaled for the secondary task
  const JointMappingResult m = inverse_.factor(arm_, J_E_, q, mapping_);
  if (!m.finite) {
    hold(ControlStatus::NumericalFailure, out);
    return;
  }
  out.damping = m.damping;
  JointVector f(arm_.dof), g(arm_.dof);
  double target = 1.0;
  if (state_.phase == Phase::Approach) {
    approachTerms(task, f, g, out);
  } else {
    target = insertionTerms(task, f, g, out);
  }
  if (task.feed_forward) {
    JointVector f_ff;
    inverse_.apply(task.ff_E, f_ff);
    f += f_ff;
  }
  // the clearance task, in the redundancy of the RCM and path tasks (never scaled for the path)
  JointVector qd_c = JointVector::Zero(arm_.dof);
  if (clearance_.valid || !clearance_task_.last().isZero(0.0)) {
    const JointVector qd_main = f + scaling_.sigma() * g;
    clearance_task_.step(arm_, kin_, J_E_, inverse_, tool_.axis_F, clearance_, config_.clearance_distance,
                         config_.clearance_gain, qd_main, qd_c);
  }
  if (!qd_c.isZero(0.0)) f += qd_c;
  if (!f.allFinite() || !g.allFinite() || !out.twist_E.allFinite()) {
    hold(ControlStatus::NumericalFailure, out);
    return;
  }
  commandScaled(f, g, target, out);
  if (state_.phase == Phase::Approach) {
    out.twist_E *= out.speed_scale * out.velocity_scale;
  } else {
    out.twist_E *= out.velocity_scale;
  }
  if (task.insertion_twist) {
    corner_.advance(out.speed_scale * out.velocity_scale * state_.path_out.alpha *
                    config_.period);
    out.v_t_W = task.v_fixed_W + out.speed_scale * task.v_dir_W;
    out.twist_E.noalias() += out.velocity_scale * (task.NT * out.v_t_W);
  }
  if (task.feed_forward) out.twist_E.noalias() += out.velocity_scale * task.ff_E;
  // the clearance term's twist: the tool's roll about its axis (its self-motion part moves no
  // flange)
  if (!qd_c.isZero(0.0)) out.twist_E.noalias() += out.velocity_scale * (J_E_ * qd_c);
  out.status = task.status;
  if (task.use_law) law_->advance(out.v_t_W, out.velocity_scale, config_.period);
}

}  // namespace rcmsim::control
