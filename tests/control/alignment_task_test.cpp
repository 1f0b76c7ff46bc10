#include "rcmsim/control/alignment_task.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>

#include "control_test_support.hpp"
#include "rcmsim/control/se3.hpp"

namespace rcmsim::control {
namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

// e1 after the flange moved for h seconds with the body twist tau; R fixed in the world
Eigen::Vector3d e1After(const Eigen::Vector3d& ER, const Eigen::Vector3d& a, const Twist& tau, double h) {
  const Eigen::Isometry3d X_EEh = se3Exp(tau, h);
  const Eigen::Vector3d ER_h = X_EEh.inverse() * ER;
  return a.cross(ER_h.normalized());
}

// random scene: ER of 0.1..0.5 m, a within ~50 degrees of u
void randomScene(std::mt19937& rng, Eigen::Vector3d& ER, Eigen::Vector3d& a) {
  std::uniform_real_distribution<double> len(0.1, 0.5);
  ER = len(rng) * test::randomUnit(rng);
  a = (ER.normalized() + 0.8 * test::randomVector(rng, 0.6)).normalized();
  if (a.dot(ER) <= 0.2 * ER.norm()) a = (ER.normalized() + 0.3 * a).normalized();
}

// an SVD pseudo-inverse of L computed here, independent of the code under test
Eigen::Matrix<double, 6, 3> referencePinv(const AlignmentInteraction& L) {
  return L.completeOrthogonalDecomposition().pseudoInverse();
}

TEST(AlignmentTask, InteractionMatrixMatchesCentralDifferences) {
  auto rng = test::seededRng(101);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Vector3d ER, a;
    randomScene(rng, ER, a);
    Twist tau;
    tau.head<3>() = test::randomVector(rng, 0.1);
    tau.tail<3>() = test::randomVector(rng, 1.0);
    const double h = test::Tol::kFdStep;
    const Eigen::Vector3d fd = (e1After(ER, a, tau, h) - e1After(ER, a, tau, -h)) / (2.0 * h);
    const Eigen::Vector3d an = AlignmentTask::interactionMatrix(ER, a) * tau;
    EXPECT_LT((fd - an).norm(), test::Tol::kFdRelative * (1.0 + an.norm())) << "trial " << trial;
    EXPECT_NE(fd, an);  // a numeric value, not the analytic one compared with itself
  }
}

TEST(AlignmentTask, InteractionMatrixHasRankTwo) {
  auto rng = test::seededRng(102);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Vector3d ER, a;
    randomScene(rng, ER, a);
    const AlignmentInteraction L = AlignmentTask::interactionMatrix(ER, a);
    const Eigen::Vector3d sv = Eigen::JacobiSVD<AlignmentInteraction>(L).singularValues();
    EXPECT_GT(sv[1], 1e-3 * sv[0]);
    EXPECT_LT(sv[2], 1e-14 * sv[0]);
    EXPECT_LT((L.transpose() * a).norm(), 1e-14);  // a spans the left null space
  }
}

TEST(AlignmentTask, AnalyticNullSpaceIsCompleteAndOrthonormal) {
  auto rng = test::seededRng(103);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Vector3d ER, a;
    randomScene(rng, ER, a);
    const AlignmentInteraction L = AlignmentTask::interactionMatrix(ER, a);
    const AlignmentNullBasis K = AlignmentTask::nullSpaceBasis(ER);
    const Matrix6d P_ref = Matrix6d::Identity() - referencePinv(L) * L;
    EXPECT_LT((L * K).norm(), test::Tol::kProjector);
    EXPECT_LT((K.transpose() * K - Eigen::Matrix4d::Identity()).norm(), test::Tol::kProjector);
    EXPECT_LT((K * K.transpose() - P_ref).norm(), 1e-12) << "trial " << trial;
  }
}

TEST(AlignmentTask, AnalyticAndSvdVariantsAgree) {
  auto rng = test::seededRng(104);
  const double lambda = 10.0;
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Vector3d ER, a;
    randomScene(rng, ER, a);
    AlignmentTaskData an, sv;
    AlignmentTask::compute(ER, a, lambda, NullSpaceMethod::Analytic, 1e-9, an);
    AlignmentTask::compute(ER, a, lambda, NullSpaceMethod::Svd, 1e-9, sv);
    const Eigen::Matrix<double, 6, 3> Lp = referencePinv(an.L);
    const Twist tau_ref = -lambda * Lp * an.e1;
    EXPECT_LT((an.L_pinv - Lp).norm(), 1e-10 * Lp.norm());
    EXPECT_LT((an.tau1 - tau_ref).norm(), 1e-12 * (1.0 + tau_ref.norm()));
    EXPECT_LT((sv.tau1 - tau_ref).norm(), 1e-12 * (1.0 + tau_ref.norm()));
    EXPECT_LT((an.N - sv.N).norm(), 1e-12);
    // the first task is solved exactly: de1/dt = L tau1 = -lambda e1
    EXPECT_LT((an.L * an.tau1 + lambda * an.e1).norm(), 1e-12);
  }
}

TEST(AlignmentTask, NullSpaceMotionLeavesE1Unchanged) {
  // a twist projected by N does not change e1 (first order): L N = 0
  auto rng = test::seededRng(105);
  Eigen::Vector3d ER, a;
  randomScene(rng, ER, a);
  AlignmentTaskData d;
  AlignmentTask::compute(ER, a, 10.0, NullSpaceMethod::Analytic, 1e-9, d);
  EXPECT_LT((d.L * d.N).norm(), test::Tol::kProjector);
}

// Erratum 2: eq (9) as printed has three columns, the third built from u_e1 = e1/|e1|
TEST(AlignmentTaskErratum, PrintedEq9IsNotTheProjector) {
  auto rng = test::seededRng(106);
  Eigen::Vector3d ER, a;
  randomScene(rng, ER, a);
  const double r = ER.norm();
  const Eigen::Vector3d u = ER / r;
  const Eigen::Vector3d e1 = a.cross(u);
  const Eigen::Vector3d ue1 = e1.normalized();
  Eigen::Matrix<double, 6, 3> K9 = Eigen::Matrix<double, 6, 3>::Zero();
  K9.block<3, 1>(0, 0) = u;
  K9.block<3, 1>(3, 1) = u;
  K9.block<3, 1>(0, 2) = r * u.cross(ue1);
  K9.block<3, 1>(3, 2) = ue1;
  const AlignmentInteraction L = AlignmentTask::interactionMatrix(ER, a);
  const Matrix6d P_ref = Matrix6d::Identity() - referencePinv(L) * L;
  EXPECT_LT((L * K9).norm(), 1e-14);                 // its columns do lie in the null space
  EXPECT_GT((K9 * K9.transpose() - P_ref).norm(), 0.5);  // but K K^T is not I - L^+ L
  // and u_e1 is undefined once the tool is aligned (the whole insertion phase): the code's
  // own e1 is exactly zero there, so eq (9)'s third column has no direction to take
  AlignmentTaskData aligned;
  AlignmentTask::compute(ER, ER.normalized(), 10.0, NullSpaceMethod::Analytic, 1e-9, aligned);
  EXPECT_LT(aligned.e1.norm(), 1e-15);  // e1 / |e1| would be the direction of rounding noise
}

}  // namespace
}  // namespace rcmsim::control
