#include "rcmsim/control/joint_mapping.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace rcmsim::control {

JointMappingResult DampedInverse::factor(const ArmModel& model, const ArmJacobian& J_E,
                                         const JointVector& q,
                                         const JointMappingSettings& settings) {
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  JointMappingResult res;
  if (!J_E.allFinite() || !q.allFinite()) {
    J_pinv_.setZero();
    qd_null_.setZero();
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
    // reference variant: J = U S V^T, J# = V S (S^2 + mu^2)^-1 U^T
    const Eigen::JacobiSVD<ArmJacobian> svd(J_E, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Matrix<double, 6, 1> sig = svd.singularValues();
    res.sigma_min = sig[5];
    const double mu2 = dampingFor(res.sigma_min);
    res.damping = std::sqrt(mu2);
    Eigen::Matrix<double, 6, 1> inv;
    for (int i = 0; i < 6; ++i) inv[i] = sig[i] > 1e-12 ? sig[i] / (sig[i] * sig[i] + mu2) : 0.0;
    J_pinv_.noalias() = svd.matrixV().leftCols<6>() * inv.asDiagonal() * svd.matrixU().transpose();
  } else {
    // J J^T once; the inverse of its LDLT gives J# and a lower bound on sigma_min^2
    const Matrix6d JJt = J_E * J_E.transpose();
    Eigen::LDLT<Matrix6d> ldlt(JJt);
    Matrix6d inv = Matrix6d::Zero();
    double bound = 0.0;
    if (ldlt.info() == Eigen::Success && (ldlt.vectorD().array() > 0.0).all()) {
      inv = ldlt.solve(Matrix6d::Identity());
      const double tr_inv = inv.trace();
      if (tr_inv > 0.0 && std::isfinite(tr_inv)) bound = 1.0 / tr_inv;
    }
    double mu2 = 0.0;
    if (bound >= thr2) {
      res.sigma_min = std::sqrt(bound);
    } else {
      const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(JJt, Eigen::EigenvaluesOnly);
      res.sigma_min = std::sqrt(std::max(eig.eigenvalues()[0], 0.0));
      mu2 = dampingFor(res.sigma_min);
      ldlt.compute(JJt + mu2 * Matrix6d::Identity());
      inv = ldlt.solve(Matrix6d::Identity());
    }
    res.damping = std::sqrt(mu2);
    J_pinv_.noalias() = J_E.transpose() * inv;
  }
  // (I - J# J) qd0
  const Twist Jqd0 = J_E * qd0;
  qd_null_ = qd0;
  qd_null_.noalias() -= J_pinv_ * Jqd0;
  if (!J_pinv_.allFinite() || !qd_null_.allFinite()) {
    J_pinv_.setZero();
    qd_null_.setZero();
    res.finite = false;
  }
  return res;
}

double uniformVelocityScale(const ArmModel& model, const JointVector& qd) {
  double s = 1.0;
  for (int i = 0; i < kArmDof; ++i) {
    const double lim = model.joints[i].qd_max;
    const double a = std::abs(qd[i]);
    if (a > lim) s = std::min(s, lim / a);
  }
  return s;
}

JointMappingResult JointMapping::map(const ArmModel& model, const ArmJacobian& J_E,
                                     const Twist& tau_E, const JointVector& q,
                                     const JointMappingSettings& settings, JointVector& qd) {
  if (!tau_E.allFinite()) {
    qd.setZero();
    JointMappingResult res;
    res.finite = false;
    return res;
  }
  DampedInverse inv;
  JointMappingResult res = inv.factor(model, J_E, q, settings);
  if (!res.finite) {
    qd.setZero();
    return res;
  }
  inv.apply(tau_E, qd);
  qd += inv.selfMotion();
  // uniform scaling to the velocity limits
  const double s = uniformVelocityScale(model, qd);
  qd *= s;
  res.scale = s;
  if (!qd.allFinite()) {
    qd.setZero();
    res.finite = false;
  }
  return res;
}

}  // namespace rcmsim::control
