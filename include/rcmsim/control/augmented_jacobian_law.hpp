// The augmented-Jacobian RCM law of Aghakhani, Geravand, Shahriari, Vendittelli and Oriolo,
// "Task control with remote center of motion constraint for minimally invasive robotic surgery",
// ICRA 2013.
#pragma once

#include "rcmsim/control/insertion_law.hpp"

namespace rcmsim::control {

/// ControlMethod::AugmentedJacobian. The RCM point is a point of the tool line,
///   p_rcm = p_E + l (p_T - p_E),   l in [0, 1] an extra variable,
/// (p_E the flange origin, p_T the tip, both on the axis), so that in E, for the flange twist
/// tau = [v; w] and the rate dl:
///   v_T   = [I, -[ET]] tau
///   v_rcm = [I, -l [ET]] tau + ET dl.
/// The tip task and the RCM constraint are stacked into one 6 x 7 augmented Jacobian J_a and
/// solved together, as in the paper's eq. (9), in the flange-twist space:
///   [tau; dl] = J_a^# [v_t_E; k_rcm (p_R - p_rcm)],   J_a^# = J_a^T (J_a J_a^T + mu^2 I)^-1.
/// With v_t = 0 the RCM error obeys de/dt = -k_rcm e exactly while J_a has full rank. J_a loses
/// rank when p_rcm reaches the tip (l = 1, the tip at the incision): mu^2 = d0^2 (1 - (s/d0)^2)
/// for s = sigma_min(J_a) < d0 = min_insertion_depth, else 0. The tip velocity gets the same
/// axial blend near the pivot as the other laws (axialBlendMatrix). The tip's return-to-path
/// gain is k_task (returnGain(): the path follower's beta is -k_task). l starts at the
/// projection of R on the tool at the switch to insertion and is integrated from the commanded
/// dl, clamped to [0, 1]. The remaining freedom (the roll about the tool axis, and the arm's
/// redundancy) is left to the minimum-norm solution and the joint mapping's self-motion.
class AugmentedJacobianLaw final : public InsertionLaw {
 public:
  const char* name() const override { return "augmented_jacobian"; }
  void reset() override;
  void start(const InsertionGeometry& geometry) override;
  void compute(const InsertionGeometry& geometry, InsertionLawOutput& out) override;
  void advance(const Eigen::Vector3d& v_t_W, double scale, double dt) override;
  /// The tip's return-to-path gain is the law's k_task: beta = -config.augmented.k_task.
  double returnGain(const ControllerConfig& config) const override {
    return -config.augmented.k_task;
  }

  /// The RCM point's parameter l along the tool (0: flange, 1: tip).
  double lineParameter() const { return l_; }
  /// m, the RCM error p_R - p_rcm (flange frame) of the last compute().
  const Eigen::Vector3d& rcmErrorE() const { return e_E_; }
  /// Sets l (tests); clamped to [0, 1].
  void setLineParameter(double l);

 private:
  double l_{1.0};
  double dl_f_{0.0};                                           // 1/s, dl at v_t = 0
  Eigen::RowVector3d dl_T_{Eigen::RowVector3d::Zero()};        // 1/m, dl per world tip velocity
  Eigen::Vector3d e_E_{Eigen::Vector3d::Zero()};
};

}  // namespace rcmsim::control
