#include "rcmsim/control/joint_mapping.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace rcmsim::control {

JointMappingResult JointMapping::map(const ArmModel& model, const ArmJacobian& J_E,
                                     const Twist& tau_E, const JointVector& q,
                                     const JointMappingSettings& settings, JointVector& qd) {
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using Matrix7d = Eigen::Matrix<double, kArmDof, kArmDof>;
  JointMappingResult res;
  if (!J_E.allFinite() || !tau_E.allFinite() || !q.allFinite()) {
    qd.setZero();
    res.finite = false;
    return res;
  }

  // damping from the smallest singular value of J (eigenvalues of J J^T, no SVD needed)
  const Matrix6d JJt = J_E * J_E.transpose();
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(JJt, Eigen::EigenvaluesOnly);
  res.sigma_min = std::sqrt(std::max(eig.eigenvalues()[0], 0.0));
  double mu2 = 0.0;
  if (res.sigma_min < settings.sigma_threshold) {
    const double r = res.sigma_min / settings.sigma_threshold;
    mu2 = settings.max_damping * settings.max_damping * (1.0 - r * r);
  }
  res.damping = std::sqrt(mu2);

  // J# = J^T (J J^T + mu^2 I)^-1
  const Eigen::LDLT<Matrix6d> ldlt(JJt + mu2 * Matrix6d::Identity());
  const Eigen::Matrix<double, kArmDof, 6> J_pinv = (ldlt.solve(J_E)).transpose();

  // self-motion towards mid-range, projected in the arm's null space
  JointVector qd0;
  for (int i = 0; i < kArmDof; ++i) {
    const double mid = 0.5 * (model.joints[i].q_min + model.joints[i].q_max);
    qd0[i] = -settings.joint_limit_gain * (q[i] - mid);
  }
  const Matrix7d N = Matrix7d::Identity() - J_pinv * J_E;
  qd.noalias() = J_pinv * tau_E;
  qd.noalias() += N * qd0;

  // uniform scaling to the velocity limits
  double s = 1.0;
  for (int i = 0; i < kArmDof; ++i) {
    const double lim = model.joints[i].qd_max;
    const double a = std::abs(qd[i]);
    if (a > lim) s = std::min(s, lim / a);
  }
  qd *= s;
  res.scale = s;
  if (!qd.allFinite()) {
    qd.setZero();
    res.finite = false;
  }
  return res;
}

}  // namespace rcmsim::control
