// Maps a flange twist to joint velocities: damped pseudo-inverse, self-motion, velocity limits.
#pragma once

#include "rcmsim/control/arm_model.hpp"

namespace rcmsim::control {

/// Settings of JointMapping (see ControllerConfig for the defaults used by ControlStack).
/// How the damped pseudo-inverse and the self-motion projector are computed.
enum class JointMappingMethod {
  Ldlt,  ///< J^T (J J^T + mu^2 I)^-1 by an LDLT of the 6x6 J J^T (the fast default)
  Svd,   ///< JacobiSVD of J: damped inverse sigma / (sigma^2 + mu^2); reference for benchmarks
};

struct JointMappingSettings {
  JointMappingMethod method{JointMappingMethod::Ldlt};  ///< see JointMappingMethod
  double max_damping{0.05};      ///< m, DLS damping mu0 when J is singular
  double sigma_threshold{0.05};  ///< m, smallest singular value of J below which damping starts
  double joint_limit_gain{0.2};  ///< 1/s, self-motion gain towards the joints' mid-range
};

/// Diagnostics of one mapping.
struct JointMappingResult {
  double sigma_min{0.0};  ///< smallest singular value of J_E (mixed units) when below the
                          ///< damping threshold; otherwise a lower bound of it (>= threshold)
  double damping{0.0};    ///< mu used (0 when far from singular)
  double scale{1.0};      ///< uniform velocity scale in (0, 1]; < 1 when a limit bound
  bool finite{true};      ///< false when J or the twist was not finite (qd set to zero)
};

/// Joint mapping of the task controller's flange twist tau = [v_E; w_E] (flange frame):
///   qd = J^# tau + (I - J^# J) qd0,   J^# = J^T (J J^T + mu^2 I)^-1,
///   mu^2 = mu0^2 (1 - (sigma_min/sigma_thr)^2) if sigma_min < sigma_thr, else 0,
///   qd0_i = -k_lim (q_i - (q_min,i + q_max,i)/2)   (pull towards mid-range, in the self-motion),
///   then qd <- s qd with s = min(1, min_i qd_max,i / |qd_i|)   (uniform scaling).
/// Far from singularities mu = 0, so J qd = s tau exactly. Uniform scaling keeps the RCM: the
/// velocity of every tool point is linear in qd, so the lateral velocity at the incision point
/// becomes s * 0 = 0, and the tip just slows down along the same direction; clipping joints
/// one by one would change the twist's direction and make the shaft slide sideways. Damping
/// (mu > 0) trades exactness for bounded joint speeds near singularities. No allocation.
/// sigma_min is needed only when it may be below sigma_thr: the Ldlt method first bounds it from
/// below, sigma_min^2 >= 1 / tr((J J^T)^-1) (the trace sums 1/lambda_i >= 1/lambda_min), from the
/// LDLT it needs anyway; the bound is tight when sigma_min is well below the other singular
/// values, i.e. near a singularity. Only when the bound is below sigma_thr^2 does it compute the
/// eigenvalues of J J^T exactly.
/// The damped pseudo-inverse J^# of one flange Jacobian and the self-motion of one q, factored
/// once so that several twists can be mapped with it (the controller maps the fixed part of its
/// twist and the part it time-scales separately). No allocation.
class DampedInverse {
 public:
  /// Factors J_E (see JointMapping) and computes the self-motion (I - J^# J) qd0 at q.
  JointMappingResult factor(const ArmModel& model, const ArmJacobian& J_E, const JointVector& q,
                            const JointMappingSettings& settings);
  /// qd = J^# tau (rad/s), no self-motion, no scaling.
  void apply(const Twist& tau_E, JointVector& qd) const;
  /// The self-motion (I - J^# J) qd0 (rad/s) of the last factor().
  const JointVector& selfMotion() const { return qd_null_; }
  /// J^# of the last factor() (dof x 6).
  const ArmJacobianInverse& pseudoInverse() const { return J_pinv_; }

 private:
  ArmJacobianInverse J_pinv_;  // dof x 6
  JointVector qd_null_;
};

/// Returns the uniform scale s = min(1, min_i qd_max,i / |qd_i|) that brings qd within the arm's
/// velocity limits.
double uniformVelocityScale(const ArmModel& model, const JointVector& qd);

class JointMapping {
 public:
  /// Fills qd (rad/s) from the flange Jacobian J_E, the twist tau_E, the joint positions q (rad)
  /// and the arm's limits; returns the diagnostics.
  static JointMappingResult map(const ArmModel& model, const ArmJacobian& J_E, const Twist& tau_E,
                                const JointVector& q, const JointMappingSettings& settings,
                                JointVector& qd);
};

}  // namespace rcmsim::control
