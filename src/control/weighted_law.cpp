#include "rcmsim/control/weighted_law.hpp"

#include <Eigen/Cholesky>

#include "rcmsim/control/se3.hpp"

namespace rcmsim::control {

void WeightedLaw::compute(const InsertionGeometry& g, InsertionLawOutput& out) {
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using Matrix36 = Eigen::Matrix<double, 3, 6>;
  const AlignmentTaskData& align = *g.alignment;
  const ControllerConfig& cfg = *g.config;
  const WeightedGains& w = cfg.weighted;
  out.status = InsertionStatus::Ok;
  const Matrix36 A_r = align.dist_ER * align.L;
  const Eigen::Vector3d b_r = -cfg.lambda * align.dist_ER * align.e1;
  // near the pivot the tip task keeps only its axial row (B_E), as in the other laws
  const Eigen::Matrix3d B_E = g.R_EW * axialBlendMatrix(g) * g.R_EW.transpose();
  Matrix36 A_t;
  A_t.leftCols<3>() = B_E;
  A_t.rightCols<3>() = -B_E * skew(g.ET_E);
  const double wr2 = w.w_rcm * w.w_rcm;
  const double wt2 = w.w_path * w.w_path;
  Matrix6d H = Matrix6d::Identity() * (w.damping * w.damping);
  H.noalias() += wr2 * (A_r.transpose() * A_r);
  H.noalias() += wt2 * (A_t.transpose() * A_t);
  const Eigen::LLT<Matrix6d> llt(H);
  const Eigen::Matrix<double, 6, 1> rhs_f = wr2 * (A_r.transpose() * b_r);
  out.tau_f = llt.solve(rhs_f);
  if (g.need_tip_map) {
    const Eigen::Matrix<double, 6, 3> rhs_t = wt2 * (A_t.transpose() * (B_E * g.R_EW));
    out.T_W = llt.solve(rhs_t);
  } else {
    out.T_W.setZero();
  }
  if (llt.info() != Eigen::Success || !out.tau_f.allFinite() || !out.T_W.allFinite()) {
    out.status = InsertionStatus::NonFinite;
    out.tau_f.setZero();
    out.T_W.setZero();
  }
}

}  // namespace rcmsim::control
