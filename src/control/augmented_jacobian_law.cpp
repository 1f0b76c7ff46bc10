#include "rcmsim/control/augmented_jacobian_law.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "rcmsim/control/se3.hpp"

namespace rcmsim::control {

void AugmentedJacobianLaw::reset() {
  l_ = 1.0;
  dl_f_ = 0.0;
  dl_T_.setZero();
  e_E_.setZero();
}

void AugmentedJacobianLaw::setLineParameter(double l) {
  l_ = std::isfinite(l) ? std::clamp(l, 0.0, 1.0) : l_;
}

void AugmentedJacobianLaw::start(const InsertionGeometry& g) {
  // the point of the tool line closest to R
  const double len2 = g.ET_E.squaredNorm();
  setLineParameter(len2 > 0.0 ? g.ER_E.dot(g.ET_E) / len2 : 1.0);
}

void AugmentedJacobianLaw::compute(const InsertionGeometry& g, InsertionLawOutput& out) {
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using Matrix67 = Eigen::Matrix<double, 6, 7>;
  const ControllerConfig& cfg = *g.config;
  out.status = InsertionStatus::Ok;
  // the stacked Jacobian of [v_T; v_rcm] over [tau; dl]; near the pivot the tip rows keep only
  // their axial part (B_E), so that the lateral RCM error is not corrected by turning about a
  // tip that sits at the incision
  const Eigen::Matrix3d S = skew(g.ET_E);
  const Eigen::Matrix3d B_W = axialBlendMatrix(g);
  const Eigen::Matrix3d B_E = g.R_EW * B_W * g.R_EW.transpose();
  Matrix67 J = Matrix67::Zero();
  J.block<3, 3>(0, 0) = B_E;
  J.block<3, 3>(0, 3) = -B_E * S;
  J.block<3, 3>(3, 0).setIdentity();
  J.block<3, 3>(3, 3) = -l_ * S;
  J.block<3, 1>(3, 6) = g.ET_E;
  const Matrix6d JJt = J * J.transpose();
  // damping only where J loses rank (the RCM point at the tip)
  const double d0 = cfg.augmented.damping;
  double mu2 = 0.0;
  {
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(JJt, Eigen::EigenvaluesOnly);
    const double s2 = std::max(eig.eigenvalues()[0], 0.0);
    if (s2 < d0 * d0) mu2 = d0 * d0 - s2;  // d0^2 (1 - (s/d0)^2)
  }
  const Eigen::LLT<Matrix6d> llt(JJt + mu2 * Matrix6d::Identity());
  Matrix6d inv = llt.solve(Matrix6d::Identity());
  const Eigen::Matrix<double, 7, 6> X = J.transpose() * inv;  // J_a^#
  e_E_ = g.ER_E - l_ * g.ET_E;
  const Eigen::Vector3d rhs_rcm = cfg.augmented.k_rcm * e_E_;
  out.tau_f.noalias() = X.topRightCorner<6, 3>() * rhs_rcm;
  dl_f_ = X.block<1, 3>(6, 3).dot(rhs_rcm);
  if (g.need_tip_map) {
    // world tip velocity -> the (blended) tip rows in E
    const Eigen::Matrix3d M = B_E * g.R_EW;
    out.T_W.noalias() = X.topLeftCorner<6, 3>() * M;
    dl_T_.noalias() = X.block<1, 3>(6, 0) * M;
  } else {
    out.T_W.setZero();
    dl_T_.setZero();
  }
  if (!out.tau_f.allFinite() || !out.T_W.allFinite() || !std::isfinite(dl_f_)) {
    out.status = InsertionStatus::NonFinite;
    out.tau_f.setZero();
    out.T_W.setZero();
    dl_f_ = 0.0;
    dl_T_.setZero();
  }
}

void AugmentedJacobianLaw::advance(const Eigen::Vector3d& v_t_W, double scale, double dt) {
  const double dl = scale * (dl_f_ + dl_T_.dot(v_t_W));
  if (std::isfinite(dl)) setLineParameter(l_ + dt * dl);
}

}  // namespace rcmsim::control
