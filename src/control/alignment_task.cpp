#include "rcmsim/control/alignment_task.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <cmath>

#include "rcmsim/control/se3.hpp"

namespace rcmsim::control {

AlignmentInteraction AlignmentTask::interactionMatrix(const Eigen::Vector3d& ER_E,
                                                      const Eigen::Vector3d& a_E) {
  const double r = ER_E.norm();
  const Eigen::Vector3d u = ER_E / r;
  // L = -(1/|ER|) [a] (I - u u^T) [I, -[ER]]
  const Eigen::Matrix3d A = -(1.0 / r) * skew(a_E) * (Eigen::Matrix3d::Identity() - u * u.transpose());
  AlignmentInteraction L;
  L.leftCols<3>() = A;
  L.rightCols<3>().noalias() = -A * skew(ER_E);
  return L;
}

AlignmentNullBasis AlignmentTask::nullSpaceBasis(const Eigen::Vector3d& ER_E) {
  const double r = ER_E.norm();
  const Eigen::Vector3d u = ER_E / r;
  // b1, b2: a right-handed orthonormal pair orthogonal to u, from the world axis least aligned
  // with u (any choice gives the same projector K K^T)
  int k = 0;
  u.cwiseAbs().minCoeff(&k);
  const Eigen::Vector3d b1 = u.cross(Eigen::Vector3d::Unit(k)).normalized();
  const Eigen::Vector3d b2 = u.cross(b1);
  const double c = 1.0 / std::sqrt(1.0 + r * r);
  AlignmentNullBasis K = AlignmentNullBasis::Zero();
  K.block<3, 1>(0, 0) = u;                       // translation along ER
  K.block<3, 1>(3, 1) = u;                       // rotation about ER
  K.block<3, 1>(0, 2) = -c * b1.cross(ER_E);     // rotation about b1 through R
  K.block<3, 1>(3, 2) = c * b1;
  K.block<3, 1>(0, 3) = -c * b2.cross(ER_E);     // rotation about b2 through R
  K.block<3, 1>(3, 3) = c * b2;
  return K;
}

void AlignmentTask::compute(const Eigen::Vector3d& ER_E, const Eigen::Vector3d& a_E,
                            double lambda, NullSpaceMethod method, double svd_rank_tolerance,
                            AlignmentTaskData& out) {
  out.dist_ER = ER_E.norm();
  out.u_E = ER_E / out.dist_ER;
  out.e1 = a_E.cross(out.u_E);
  out.L = interactionMatrix(ER_E, a_E);

  if (method == NullSpaceMethod::Analytic) {
    // a spans the left null space of L (L^T a = 0), so L L^T + a a^T is invertible while L has
    // rank 2, and L^+ = L^T (L L^T)^+ = L^T (L L^T + a a^T)^-1
    const Eigen::Matrix3d G = out.L * out.L.transpose() + a_E * a_E.transpose();
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(G);
    out.L_pinv.transpose() = ldlt.solve(out.L);
    out.K = nullSpaceBasis(ER_E);
    out.N.noalias() = out.K * out.K.transpose();
  } else {
    // reference: SVD pseudo-inverse and null space I - V_r V_r^T
    const Eigen::JacobiSVD<AlignmentInteraction> svd(out.L, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector3d& sv = svd.singularValues();
    const double tol = svd_rank_tolerance * sv[0];
    out.L_pinv.setZero();
    out.N.setIdentity();
    out.K.setZero();
    for (int i = 0; i < 3; ++i) {
      if (!(sv[i] > tol)) break;
      const auto v = svd.matrixV().col(i);
      out.L_pinv.noalias() += (v / sv[i]) * svd.matrixU().col(i).transpose();
      out.N.noalias() -= v * v.transpose();
    }
  }
  out.tau1.noalias() = -lambda * out.L_pinv * out.e1;
}

}  // namespace rcmsim::control
