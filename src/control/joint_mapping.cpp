#include "rcmsim/control/joint_mapping.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

namespace rcmsim::control {

namespace {

double dampingFor(double sigma_min, const JointMappingSettings& settings) {
  if (sigma_min >= settings.sigma_threshold) return 0.0;
  const double r = sigma_min / settings.sigma_threshold;
  return settings.max_damping * settings.max_damping * (1.0 - r * r);
}

// the self-motion towards mid-range (a continuous joint has no mid-range: no pull)
template <typename Vec>
void midRangePull(const ArmModel& model, const JointVector& q, double gain, Vec& qd0) {
  for (int i = 0; i < model.dof; ++i) {
    const RevoluteJoint& j = model.joints[i];
    qd0[i] = j.limited() ? -gain * (q[i] - 0.5 * (j.q_min + j.q_max)) : 0.0;
  }
}

using Matrix6 = Eigen::Matrix<double, 6, 6>;

// A = L L^T for a symmetric 6 x 6 A, L lower triangular, in plain loops (Eigen's LDLT solves
// against the identity through its general triangular solver: a quarter of a control step);
// false, L unusable, when a pivot is not > 0 (A not positive definite)
bool cholesky6(const Matrix6& A, Matrix6& L) {
  L.setZero();
  for (int j = 0; j < 6; ++j) {
    double d = A(j, j);
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    L(j, j) = std::sqrt(d);
    const double inv_d = 1.0 / L(j, j);
    for (int i = j + 1; i < 6; ++i) {
      double s = A(i, j);
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s * inv_d;
    }
  }
  return true;
}

// the inverse of a lower-triangular L with a positive diagonal (lower triangular)
void lowerInverse6(const Matrix6& L, Matrix6& Li) {
  Li.setZero();
  for (int j = 0; j < 6; ++j) {
    Li(j, j) = 1.0 / L(j, j);
    for (int i = j + 1; i < 6; ++i) {
      double s = 0.0;
      for (int k = j; k < i; ++k) s -= L(i, k) * Li(k, j);
      Li(i, j) = s / L(i, i);
    }
  }
}

// the Ldlt method at a joint count N fixed at compile time (the per-step path: N = 6 or 7, so
// that Eigen unrolls the small products as it did for the 7-joint arm alone)
template <int N>
JointMappingResult factorLdlt(const ArmModel& model, const ArmJacobian& J_E, const JointVector& q,
                              const JointMappingSettings& settings, ArmJacobianInverse& J_pinv,
                              JointVector& qd_null) {
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using JacobianN = Eigen::Matrix<double, 6, N>;
  using InverseN = Eigen::Matrix<double, N, 6>;
  using VectorN = Eigen::Matrix<double, N, 1>;
  JointMappingResult res;
  const JacobianN J = J_E;
  VectorN qd0;
  midRangePull(model, q, settings.joint_limit_gain, qd0);
  const double thr2 = settings.sigma_threshold * settings.sigma_threshold;
  // J J^T = L L^T once: (J J^T)^-1 = L^-T L^-1, whose trace |L^-1|_F^2 bounds sigma_min^2 from
  // below, and J# = J^T (J J^T)^-1 = (L^-1 J)^T L^-1
  const Matrix6d JJt = J * J.transpose();
  Matrix6d L, Li;
  double bound = 0.0;
  if (cholesky6(JJt, L)) {
    lowerInverse6(L, Li);
    const double tr_inv = Li.squaredNorm();
    if (tr_inv > 0.0 && std::isfinite(tr_inv)) bound = 1.0 / tr_inv;
  }
  double mu2 = 0.0;
  if (bound >= thr2) {
    res.sigma_min = std::sqrt(bound);
  } else {
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(JJt, Eigen::EigenvaluesOnly);
    res.sigma_min = std::sqrt(std::max(eig.eigenvalues()[0], 0.0));
    mu2 = dampingFor(res.sigma_min, settings);
    // damped: J J^T + mu^2 I is positive definite for mu > 0; mu = 0 here only for a J whose
    // bound was lost to rounding, and then the undamped factor holds
    if (!cholesky6(JJt + mu2 * Matrix6d::Identity(), L)) {
      J_pinv.setConstant(N, 6, std::numeric_limits<double>::quiet_NaN());
      qd_null.setConstant(N, std::numeric_limits<double>::quiet_NaN());
      return res;
    }
    lowerInverse6(L, Li);
  }
  res.damping = std::sqrt(mu2);
  const JacobianN B = Li * J;  // fixed-size dense products: unrolled
  const InverseN Jp = B.transpose() * Li;
  // (I - J# J) qd0
  const Twist Jqd0 = J * qd0;
  VectorN null = qd0;
  null.noalias() -= Jp * Jqd0;
  J_pinv = Jp;
  qd_null = null;
  return res;
}

}  // namespace

JointMappingResult DampedInverse::factor(const ArmModel& model, const ArmJacobian& J_E,
                                         const JointVector& q,
                                         const JointMappingSettings& settings) {
  JointMappingResult res;
  if (J_E.cols() != model.dof || q.size() != model.dof || !J_E.allFinite() || !q.allFinite()) {
    J_pinv_.setZero(model.dof, 6);
    qd_null_.setZero(model.dof);
    res.finite = false;
    return res;
  }
  if (settings.method == JointMappingMethod::Svd) {
    // reference variant: J = U S V^T, J# = V S (S^2 + mu^2)^-1 U^T
    JointVector qd0(model.dof);
    midRangePull(model, q, settings.joint_limit_gain, qd0);
    const Eigen::JacobiSVD<ArmJacobian> svd(J_E, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Matrix<double, 6, 1> sig = svd.singularValues();
    res.sigma_min = sig[5];
    const double mu2 = dampingFor(res.sigma_min, settings);
    res.damping = std::sqrt(mu2);
    Eigen::Matrix<double, 6, 1> inv;
    for (int i = 0; i < 6; ++i) inv[i] = sig[i] > 1e-12 ? sig[i] / (sig[i] * sig[i] + mu2) : 0.0;
    J_pinv_.noalias() = svd.matrixV().leftCols<6>() * inv.asDiagonal() * svd.matrixU().transpose();
    const Twist Jqd0 = J_E * qd0;
    qd_null_ = qd0;
    qd_null_.noalias() -= J_pinv_ * Jqd0;
  } else if (model.dof == 7) {
    res = factorLdlt<7>(model, J_E, q, settings, J_pinv_, qd_null_);
  } else {
    res = factorLdlt<6>(model, J_E, q, settings, J_pinv_, qd_null_);
  }
  if (!J_pinv_.allFinite() || !qd_null_.allFinite()) {
    J_pinv_.setZero(model.dof, 6);
    qd_null_.setZero(model.dof);
    res.finite = false;
  }
  return res;
}

void DampedInverse::apply(const Twist& tau_E, JointVector& qd) const {
  const Eigen::Index n = J_pinv_.rows();
  qd.resize(n);
  if (n == 7) {
    Eigen::Map<Eigen::Matrix<double, 7, 1>>(qd.data()).noalias() =
        Eigen::Map<const Eigen::Matrix<double, 7, 6>>(J_pinv_.data()) * tau_E;
  } else if (n == 6) {
    Eigen::Map<Eigen::Matrix<double, 6, 1>>(qd.data()).noalias() =
        Eigen::Map<const Eigen::Matrix<double, 6, 6>>(J_pinv_.data()) * tau_E;
  } else {
    qd.noalias() = J_pinv_ * tau_E;
  }
}

double uniformVelocityScale(const ArmModel& model, const JointVector& qd) {
  double s = 1.0;
  for (int i = 0; i < model.dof; ++i) {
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
    qd.setZero(model.dof);
    JointMappingResult res;
    res.finite = false;
    return res;
  }
  DampedInverse inv;
  JointMappingResult res = inv.factor(model, J_E, q, settings);
  if (!res.finite) {
    qd.setZero(model.dof);
    return res;
  }
  inv.apply(tau_E, qd);
  qd += inv.selfMotion();
  // uniform scaling to the velocity limits
  const double s = uniformVelocityScale(model, qd);
  qd *= s;
  res.scale = s;
  if (!qd.allFinite()) {
    qd.setZero(model.dof);
    res.finite = false;
  }
  return res;
}

}  // namespace rcmsim::control
