#include "rcmsim/control/joint_mapping.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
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

  // self-motion towards mid-range
  JointVector qd0;
  for (int i = 0; i < kArmDof; ++i) {
    const double mid = 0.5 * (model.joints[i].q_min + model.joints[i].q_max);
    qd0[i] = -settings.joint_limit_gain * (q[i] - mid);
  }
  const double thr2 = settings.sigma_threshold * settings.sigma_threshold;
  auto dampingFor = [&](double sigma_min) {
    if (sigma_min >= settings.sigma_threshold) return 0.0;
    const double r = sigma_min / settings.sigma_threshold;
    return settings.max_damping * settings.max_damping * (1.0 - r * r);
  };

  if (settings.method == JointMappingMethod::Svd) {
    // reference variant: J = U S V^T, J# = V S (S^2 + mu^2)^-1 U^T, N = I - J# J
    const Eigen::JacobiSVD<ArmJacobian> svd(J_E, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Matrix<double, 6, 1> sig = svd.singularValues();
    res.sigma_min = sig[5];
    const double mu2 = dampingFor(res.sigma_min);
    res.damping = std::sqrt(mu2);
    Eigen::Matrix<double, 6, 1> inv;
    for (int i = 0; i < 6; ++i) inv[i] = sig[i] > 1e-12 ? sig[i] / (sig[i] * sig[i] + mu2) : 0.0;
    const Eigen::Matrix<double, kArmDof, 6> J_pinv =
        svd.matrixV().leftCols<6>() * inv.asDiagonal() * svd.matrixU().transpose();
    const Matrix7d N = Matrix7d::Identity() - J_pinv * J_E;
    qd.noalias() = J_pinv * tau_E;
    qd.noalias() += N * qd0;
  } else {
    // J J^T once; its LDLT gives a lower bound on sigma_min^2 and, when undamped, the solve
    const Matrix6d JJt = J_E * J_E.transpose();
    Eigen::LDLT<Matrix6d> ldlt(JJt);
    double bound = 0.0;
    if (ldlt.info() == Eigen::Success && (ldlt.vectorD().array() > 0.0).all()) {
      const double tr_inv = ldlt.solve(Matrix6d::Identity()).trace();
      if (tr_inv > 0.0 && std::isfinite(tr_inv)) bound = 1.0 / tr_inv;
    }
    double mu2 = 0.0;
    if (bound >= thr2) {
      res.sigma_min = std::sqrt(bound);
    } else {
      const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(JJt, Eigen::EigenvaluesOnly);
      res.sigma_min = std::sqrt(std::max(eig.eigenvalues()[0], 0.0));
      mu2 = dampingFor(res.sigma_min);
      if (mu2 > 0.0) ldlt.compute(JJt + mu2 * Matrix6d::Identity());
    }
    res.damping = std::sqrt(mu2);
    // qd = J# tau + (I - J# J) qd0 = J^T y + qd0 - J^T z, with (J J^T + mu^2) [y z] = [tau, J qd0]
    const Twist y = ldlt.solve(tau_E);
    const Twist z = ldlt.solve(J_E * qd0);
    qd.noalias() = J_E.transpose() * (y - z);
    qd += qd0;
  }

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
