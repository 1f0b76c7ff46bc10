#include "rcmsim/control/insertion_task.hpp"

#include <gtest/gtest.h>

#include "control_test_support.hpp"

namespace rcmsim::control {
namespace {

struct Geometry {
  Eigen::Vector3d a, ET, ER, TR;
};

// tool axis a, tip at ET = l a, incision R inside the tool's reach at depth 5..80 mm, slightly
// off the axis when misaligned > 0 (rad)
Geometry randomGeometry(std::mt19937& rng, double misaligned) {
  std::uniform_real_distribution<double> depth(0.005, 0.08);
  Geometry g;
  g.a = test::randomUnit(rng);
  g.ET = 0.2 * g.a;
  const Eigen::Vector3d dir = (g.a + misaligned * test::randomVector(rng)).normalized();
  // R between E and T: the tip is past the incision by `depth`
  g.ER = g.ET - depth(rng) * dir;
  g.TR = g.ER - g.ET;
  return g;
}

Eigen::Vector3d lateral(const Eigen::Vector3d& v, const Eigen::Vector3d& a) { return v - a.dot(v) * a; }

// velocity of the tool's body point at R and of the tip for the twist tau
Eigen::Vector3d pointVelocity(const Twist& tau, const Eigen::Vector3d& EP) {
  return tau.head<3>() + tau.tail<3>().cross(EP);
}

class InsertionTwist : public ::testing::TestWithParam<double> {};

TEST_P(InsertionTwist, TipFollowsCommandAndShaftDoesNotSlideSideways) {
  auto rng = test::seededRng(301);
  for (int trial = 0; trial < 100; ++trial) {
    const Geometry g = randomGeometry(rng, GetParam());
    const Eigen::Vector3d v_t = test::randomVector(rng, 0.003);
    InsertionStatus st;
    const Twist tau = InsertionTask::twist(v_t, g.TR, g.ET, g.a, 1e-3, 0.1, st);
    ASSERT_EQ(st, InsertionStatus::Ok);
    const double scale = v_t.norm();
    EXPECT_LT((pointVelocity(tau, g.ET) - v_t).norm(), test::Tol::kExact * scale) << "trial " << trial;
    EXPECT_LT(lateral(pointVelocity(tau, g.ER), g.a).norm(), test::Tol::kExact * scale)
        << "trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(AlignedAndSlightlyMisaligned, InsertionTwist, ::testing::Values(0.0, 0.02));

// Erratum 3 (negative test): with eq (15)'s printed sign the same check fails, and the shaft
// slides at R at twice the tip's lateral speed
TEST(InsertionTwistErratum, PrintedSignSlidesAtIncision) {
  auto rng = test::seededRng(302);
  int failures = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Geometry g = randomGeometry(rng, 0.0);
    const Eigen::Vector3d v_t = test::randomVector(rng, 0.003);
    InsertionStatus st;
    const Twist tau = InsertionTask::twist(v_t, g.TR, g.ET, g.a, 1e-3, 0.1, st, InsertionSign::AsPrinted);
    const double slide = lateral(pointVelocity(tau, g.ER), g.a).norm();
    if (slide > test::Tol::kExact * v_t.norm()) ++failures;
    EXPECT_NEAR(slide, 2.0 * lateral(v_t, g.a).norm(), 1e-12);
  }
  EXPECT_EQ(failures, 100);
}

TEST(InsertionTwistErratum, OneMillimetrePerSecondLateralGivesTwoAtR) {
  const Eigen::Vector3d a(0, 0, 1), ET(0, 0, 0.2), ER(0, 0, 0.15);
  const Eigen::Vector3d v_t(0.001, 0, 0);
  InsertionStatus st;
  const Twist good = InsertionTask::twist(v_t, ER - ET, ET, a, 1e-3, 0.1, st);
  const Twist bad = InsertionTask::twist(v_t, ER - ET, ET, a, 1e-3, 0.1, st, InsertionSign::AsPrinted);
  EXPECT_NEAR(pointVelocity(good, ER).norm(), 0.0, 1e-15);
  EXPECT_NEAR(pointVelocity(bad, ER).norm(), 0.002, 1e-15);
}

TEST(InsertionTwistGuards, TipAtIncisionKeepsOnlyAxialMotion) {
  const Eigen::Vector3d a(0, 0, 1), ET(0, 0, 0.2);
  const Eigen::Vector3d TR(0, 0, -1e-5);
  InsertionStatus st;
  const Twist tau = InsertionTask::twist(Eigen::Vector3d(0.002, 0, 0.003), TR, ET, a, 1e-3, 0.1, st);
  EXPECT_EQ(st, InsertionStatus::TipAtIncision);
  EXPECT_TRUE(tau.allFinite());
  EXPECT_NEAR(tau[2], 0.003, 1e-15);
  EXPECT_EQ(tau[0], 0.0);
  EXPECT_EQ(tau.tail<3>().norm(), 0.0);
  // even |TR| = 0 exactly
  const Twist tau0 = InsertionTask::twist(Eigen::Vector3d(0.002, 0, 0.003), Eigen::Vector3d::Zero(), ET, a, 1e-3, 0.1, st);
  EXPECT_TRUE(tau0.allFinite());
}

TEST(InsertionTwistGuards, IncisionBesideAxisGivesZeroTwist) {
  const Eigen::Vector3d a(0, 0, 1), ET(0, 0, 0.2);
  const Eigen::Vector3d TR(0.01, 0, 0);  // a.TR = 0
  InsertionStatus st;
  const Twist tau = InsertionTask::twist(Eigen::Vector3d(0.002, 0, 0.003), TR, ET, a, 1e-3, 0.1, st);
  EXPECT_EQ(st, InsertionStatus::TipBesideAxis);
  EXPECT_EQ(tau.norm(), 0.0);
}

TEST(InsertionTwistGuards, NonFiniteInputGivesZeroTwist) {
  const Eigen::Vector3d a(0, 0, 1), ET(0, 0, 0.2), TR(0, 0, -0.02);
  InsertionStatus st;
  const Twist tau = InsertionTask::twist(Eigen::Vector3d(NAN, 0, 0), TR, ET, a, 1e-3, 0.1, st);
  EXPECT_EQ(st, InsertionStatus::NonFinite);
  EXPECT_EQ(tau.norm(), 0.0);
}

}  // namespace
}  // namespace rcmsim::control
