#include "rcmsim/control/clearance_task.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rcmsim::control {

CommandLimits scaledLimits(const CommandLimits& limits, double share) {
  if (!(share > 0.0 && share <= 1.0)) throw std::invalid_argument("clearance: share must be in (0, 1]");
  CommandLimits l = limits;
  l.velocity *= share;
  l.acceleration *= share;
  l.jerk *= share;
  return l;
}

ClearanceTask::ClearanceTask(const CommandLimits& limits, double period, double share)
    : bound_(JointVector::Zero(limits.dof())), period_(period), desired_(JointVector::Zero(limits.dof())),
      x1_(JointVector::Zero(limits.dof())), out_(JointVector::Zero(limits.dof())) {
  const CommandLimits l = scaledLimits(limits, share);
  l.validate();
  if (!(period > 0.0) || !std::isfinite(period)) {
    throw std::invalid_argument("clearance: the control period must be > 0 s");
  }
  for (int i = 0; i < l.dof(); ++i) {
    bound_[i] = std::min({l.velocity[i], 0.5 * l.acceleration[i] * kTau, 0.25 * l.jerk[i] * kTau * kTau});
  }
}

void ClearanceTask::reset() {
  desired_.setZero();
  x1_.setZero();
  out_.setZero();
  shortfall_ = 0.0;
}

void ClearanceTask::step(const ArmModel& arm, const KinematicsData& kin, const ArmJacobian& J_E,
                         const DampedInverse& inverse, const Eigen::Vector3d& axis_F,
                         const ClearanceReading& r, double distance, double gain,
                         const JointVector& qd_main, JointVector& qd_c) {
  const int n = arm.dof;
  desired_.setZero(n);
  shortfall_ = 0.0;
  const bool active = r.valid && gain > 0.0 && std::isfinite(r.distance_m) && r.distance_m < distance &&
                      r.moved_by > 0 && r.p_W.allFinite() && r.n_W.allFinite();
  if (active) {
    // the row n^T J_p of the part's point: joints 1..moved_by move it
    JointVector row = JointVector::Zero(n);
    const int m = std::min(r.moved_by, n);
    for (int i = 0; i < m; ++i) {
      const Eigen::Vector3d z = kin.X_WJ[i].linear() * arm.joints[i].axis_J;
      row[i] = r.n_W.dot(z.cross(r.p_W - kin.X_WJ[i].translation()));
    }
    const double want = std::min(gain * (distance - r.distance_m), kMaxSpeed);
    const double delta = want - row.dot(qd_main);
    if (delta > 0.0) {
      // the flange's self-motion P row^T and the roll b
      const ArmJacobianInverse& Jp = inverse.pseudoInverse();
      JointVector P_row = row;
      const Twist J_row = J_E * row;
      P_row.noalias() -= Jp * J_row;
      Twist t_roll = Twist::Zero();
      t_roll.tail<3>() = axis_F.normalized();
      JointVector b(n);
      inverse.apply(t_roll, b);
      const double rb = row.dot(b);
      const double den = row.dot(P_row) + rb * rb;
      // a part the redundancy cannot move (den ~ 0) is left to the other tasks
      if (den > 1e-9 && std::isfinite(den)) {
        desired_ = (P_row + rb * b) * (delta / den);
        shortfall_ = delta;
      }
    }
  }
  if (!desired_.allFinite()) desired_.setZero(n);
  // uniformly within the per-joint bound, then the two low-passes
  double scale = 1.0;
  for (int i = 0; i < n; ++i) {
    const double a = std::abs(desired_[i]);
    if (a > bound_[i]) scale = std::min(scale, bound_[i] / a);
  }
  // exact discretisation of each low-pass: k <= period / kTau at any period
  const double k = 1.0 - std::exp(-period_ / kTau);
  x1_ += k * (scale * desired_ - x1_);
  out_ += k * (x1_ - out_);
  // back onto this step's span(B): the self-motion part and the roll about the axis
  const ArmJacobianInverse& Jp = inverse.pseudoInverse();
  const Twist t = J_E * out_;
  JointVector proj = out_;
  proj.noalias() -= Jp * t;
  Twist t_roll = Twist::Zero();
  t_roll.tail<3>() = axis_F.normalized();
  proj.noalias() += Jp * (t_roll * t_roll.dot(t));
  if (!proj.allFinite()) proj.setZero(n);
  out_ = proj;
  qd_c = out_;
}

}  // namespace rcmsim::control
