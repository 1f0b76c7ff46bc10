// The first (highest-priority) task: align the tool axis with the incision point (paper eqs 1-9).
#pragma once

#include <Eigen/Geometry>

#include "rcmsim/control/arm_model.hpp"
#include "rcmsim/control/controller_config.hpp"

namespace rcmsim::control {

using AlignmentInteraction = Eigen::Matrix<double, 3, 6>;  ///< L, maps a twist to de1/dt
using TwistProjector = Eigen::Matrix<double, 6, 6>;        ///< projector on twists
using AlignmentNullBasis = Eigen::Matrix<double, 6, 4>;    ///< K, orthonormal null-space basis

/// Everything the alignment task computes in one step, all in the flange frame E.
struct AlignmentTaskData {
  Eigen::Vector3d u_E{Eigen::Vector3d::Zero()};   ///< unit vector from E to the incision point R
  double dist_ER{0.0};                            ///< m, |ER|
  Eigen::Vector3d e1{Eigen::Vector3d::Zero()};    ///< alignment error a x u (dimensionless)
  AlignmentInteraction L{AlignmentInteraction::Zero()};  ///< de1/dt = L tau (1/m, 1)
  Eigen::Matrix<double, 6, 3> L_pinv{Eigen::Matrix<double, 6, 3>::Zero()};  ///< L^+
  AlignmentNullBasis K{AlignmentNullBasis::Zero()};  ///< analytic basis (Analytic method only)
  TwistProjector N{TwistProjector::Zero()};        ///< null-space projector I - L^+ L
  Twist tau1{Twist::Zero()};                       ///< -lambda L^+ e1, [m/s; rad/s]
};

/// The alignment task e1 = a x u of the paper (a = tool axis, u = unit E-to-R vector, both in the
/// flange frame E), with de1/dt = L tau for the flange twist tau = [v_E; w_E] and the fixed
/// incision point R:
///   L = -(1/|ER|) [a] (I - u u^T) [I, -[ER]].
/// L has rank 2 (e1 is orthogonal to a and to u), so tau1 = -lambda L^+ e1 uses a rank-2
/// pseudo-inverse. Analytic: L^+ = L^T (L L^T + a a^T)^-1 (a spans the left null space of L) and
/// N = K K^T with the orthonormal basis K = [[u;0], [0;u], [-(b1 x ER); b1]/c, [-(b2 x ER); b2]/c],
/// c = sqrt(1 + |ER|^2), b1, b2 unit, orthogonal to u and to each other: translation along ER and
/// every rotation about R. Svd: JacobiSVD of L. Preconditions: |ER| > 0, a unit, and a.u > 0
/// (the rank is 2 only while a is not orthogonal to u; ControlStack guards this). No allocation.
class AlignmentTask {
 public:
  /// Computes e1, L, tau1 = -lambda L^+ e1 and the null-space projector N into `out`, from the
  /// vector ER_E (m) from the flange origin to R and the unit tool axis a_E, both in E.
  static void compute(const Eigen::Vector3d& ER_E, const Eigen::Vector3d& a_E, double lambda,
                      NullSpaceMethod method, double svd_rank_tolerance, AlignmentTaskData& out);

  /// Returns the interaction matrix L of e1 (see the class comment) for ER_E and a_E in E.
  static AlignmentInteraction interactionMatrix(const Eigen::Vector3d& ER_E,
                                                const Eigen::Vector3d& a_E);

  /// Returns the orthonormal 4-column basis K of the null space of L (no SVD), for ER_E != 0.
  static AlignmentNullBasis nullSpaceBasis(const Eigen::Vector3d& ER_E);
};

}  // namespace rcmsim::control
