// The insertion laws' defining properties, on a free rigid tool (no arm): the flange pose is
// integrated exactly with the law's twist (se3Exp), so that what is tested is the law alone.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "control_test_support.hpp"
#include "rcmsim/control/augmented_jacobian_law.hpp"
#include "rcmsim/control/se3.hpp"
#include "rcmsim/control/task_priority_law.hpp"
#include "rcmsim/control/weighted_law.hpp"

namespace rcmsim::control {
namespace {

// everything a law needs at one flange pose
struct Scene {
  ControllerConfig cfg;
  ToolModel tool = test::defaultTool();
  Eigen::Vector3d p_WR{0.55, 0.0, 0.25};
  AlignmentTaskData align;
  InsertionGeometry g;

  // fills g (and the alignment task) for the flange pose X_WF
  void at(const Eigen::Isometry3d& X_WF) {
    const Eigen::Matrix3d R_EW = X_WF.linear().transpose();
    g.R_EW = R_EW;
    g.a_E = tool.axis_F;
    g.ET_E = tool.p_FT();
    g.ER_E = R_EW * (p_WR - X_WF.translation());
    g.TR_E = g.ER_E - g.ET_E;
    g.tip_to_incision_m = g.TR_E.norm();
    AlignmentTask::compute(g.ER_E, g.a_E, cfg.lambda, cfg.null_space, cfg.svd_rank_tolerance, align);
    g.alignment = &align;
    g.config = &cfg;
    g.need_tip_map = true;
  }
  // a flange pose with the tip `depth` past R along the axis, the axis tilted by `tilt` (rad)
  // about a random horizontal axis, and the shaft `offset` (m) beside R
  Eigen::Isometry3d pose(std::mt19937& rng, double depth, double tilt, const Eigen::Vector3d& offset_W) const {
    const Eigen::Vector3d r = test::randomVector(rng);
    const Eigen::Vector3d axis = Eigen::Vector3d(r.x(), r.y(), 0.0).normalized();
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    // tool axis (flange z) pointing down (-z world), tilted
    X.linear() = Eigen::AngleAxisd(tilt, axis).toRotationMatrix() *
                 Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Vector3d a_W = X.linear() * tool.axis_F;
    X.translation() = p_WR + offset_W - (tool.length - depth) * a_W;
    return X;
  }
};

// m/s, velocity of the tool point at p_E (flange frame) under the twist tau_E
Eigen::Vector3d pointVelocity(const Twist& tau_E, const Eigen::Vector3d& p_E) {
  return tau_E.head<3>() + tau_E.tail<3>().cross(p_E);
}

// m, the distance from R to the tool line
double lineDistance(const Scene& s) {
  const Eigen::Vector3d& a = s.g.a_E;
  return (s.g.ER_E - a.dot(s.g.ER_E) * a).norm();
}

TEST(TaskPriorityLaw, TheTipTaskLiesInTheNullSpaceOfTheRcmTask) {
  std::mt19937 rng = test::seededRng(11);
  Scene s;
  TaskPriorityLaw law;
  InsertionLawOutput out;
  std::uniform_real_distribution<double> depth(0.005, 0.08), tilt(0.0, 0.4);
  for (int trial = 0; trial < 200; ++trial) {
    s.at(s.pose(rng, depth(rng), tilt(rng), test::randomVector(rng, 2e-4)));
    law.compute(s.g, out);
    ASSERT_EQ(out.status, InsertionStatus::Ok);
    // L (T_W v) = 0 for every tip velocity: the path task leaves the alignment rate alone
    const Eigen::Matrix3d LT = s.align.L * out.T_W;
    EXPECT_LT(LT.norm(), 1e-12 * s.align.L.norm() * out.T_W.norm()) << "trial " << trial;
    EXPECT_TRUE(out.tau_f == s.align.tau1);
  }
  // negative control: the insertion twist without the projector does change the alignment
  s.at(s.pose(rng, 0.03, 0.3, Eigen::Vector3d(2e-4, 0, 0)));
  Eigen::Matrix<double, 6, 3> T_E;
  for (int c = 0; c < 3; ++c) {
    InsertionStatus st;
    T_E.col(c) = InsertionTask::twist(s.g.R_EW.col(c), s.g.TR_E, s.g.ET_E, s.g.a_E, 0.0, 0.1, st);
  }
  EXPECT_GT((s.align.L * T_E).norm(), 1e-6);
}

TEST(TaskPriorityLaw, TheTipMovesAtTheAskedVelocityAwayFromThePivot) {
  std::mt19937 rng = test::seededRng(12);
  Scene s;
  TaskPriorityLaw law;
  InsertionLawOutput out;
  for (int trial = 0; trial < 50; ++trial) {
    // aligned (offset 0): N leaves the pivoting insertion twist unchanged
    s.at(s.pose(rng, 0.04, 0.2, Eigen::Vector3d::Zero()));
    law.compute(s.g, out);
    const Eigen::Vector3d v_W = test::randomVector(rng, 0.003);
    const Twist tau = out.T_W * v_W;
    const Eigen::Vector3d v_tip_W = s.g.R_EW.transpose() * pointVelocity(tau, s.g.ET_E);
    EXPECT_LT((v_tip_W - v_W).norm(), 1e-12 * v_W.norm()) << "trial " << trial;
  }
}

// integrates a free tool under a law with no path motion; returns |e(t)| samples
struct DecayRun {
  std::vector<double> t, rcm, line_parameter;
};

DecayRun integrate(InsertionLaw& law, Scene& s, Eigen::Isometry3d X_WF, double dt, int steps,
                   const std::function<double()>& error) {
  DecayRun r;
  s.at(X_WF);
  law.start(s.g);
  InsertionLawOutput out;
  for (int k = 0; k <= steps; ++k) {
    s.at(X_WF);
    law.compute(s.g, out);
    r.t.push_back(k * dt);
    r.rcm.push_back(error());
    if (auto* aj = dynamic_cast<AugmentedJacobianLaw*>(&law)) r.line_parameter.push_back(aj->lineParameter());
    X_WF = X_WF * se3Exp(out.tau_f, dt);
    law.advance(Eigen::Vector3d::Zero(), 1.0, dt);
  }
  return r;
}

TEST(AugmentedJacobianLaw, WithNoPathMotionTheRcmErrorDecaysExponentiallyAtKrcm) {
  for (double k_rcm : {10.0, 25.0}) {
    std::mt19937 rng = test::seededRng(13);
    Scene s;
    s.cfg.augmented.k_rcm = k_rcm;
    AugmentedJacobianLaw law;
    const double dt = 1e-4;
    const Eigen::Isometry3d X0 = s.pose(rng, 0.04, 0.25, Eigen::Vector3d(3e-4, -2e-4, 0.0));
    DecayRun r = integrate(law, s, X0, dt, 3000, [&] { return law.rcmErrorE().norm(); });
    const double e0 = r.rcm.front();
    ASSERT_GT(e0, 1e-4);
    double worst = 0.0;
    for (std::size_t k = 100; k < r.t.size(); k += 100) {
      const double expected = e0 * std::exp(-k_rcm * r.t[k]);
      worst = std::max(worst, std::abs(r.rcm[k] / expected - 1.0));
    }
    std::printf("k_rcm %.0f: e0 %.3g m, e(0.3 s) %.3g m, worst relative gap to e0 exp(-k t) %.2g\n",
                k_rcm, e0, r.rcm.back(), worst);
    // explicit Euler on de/dt = -k e: a relative gap of about k^2 dt t / 2
    EXPECT_LT(worst, k_rcm * k_rcm * dt * 0.3);
    // lambda stays on the tool, strictly between flange and tip
    for (double l : r.line_parameter) {
      EXPECT_GT(l, 0.0);
      EXPECT_LT(l, 1.0);
    }
  }
}

TEST(AugmentedJacobianLaw, LambdaTracksTheIncisionAlongTheToolAndTheLineErrorVanishes) {
  std::mt19937 rng = test::seededRng(14);
  Scene s;
  AugmentedJacobianLaw law;
  const Eigen::Isometry3d X0 = s.pose(rng, 0.05, 0.1, Eigen::Vector3d(4e-4, 0.0, 0.0));
  s.at(X0);
  law.start(s.g);
  // start lambda 5 mm off: the RCM point must slide back to R's projection
  law.setLineParameter(law.lineParameter() - 0.005 / s.tool.length);
  const DecayRun r = integrate(law, s, X0, 1e-3, 2000, [&] { return lineDistance(s); });
  // e^-20 after 2 s at k_rcm 10
  EXPECT_LT(r.rcm.back(), 1e-7 * r.rcm.front());
  const double l_expected = s.g.ER_E.dot(s.g.ET_E) / s.g.ET_E.squaredNorm();
  EXPECT_NEAR(r.line_parameter.back(), l_expected, 1e-8);
}

TEST(AugmentedJacobianLaw, TipRowsAreExactAwayFromThePivot) {
  std::mt19937 rng = test::seededRng(15);
  Scene s;
  AugmentedJacobianLaw law;
  InsertionLawOutput out;
  for (int trial = 0; trial < 50; ++trial) {
    s.at(s.pose(rng, 0.05, 0.3, test::randomVector(rng, 1e-4)));
    law.start(s.g);
    law.compute(s.g, out);
    const Eigen::Vector3d v_W = test::randomVector(rng, 0.003);
    const Twist tau = out.tau_f + out.T_W * v_W;
    // the tip moves at v_t plus what the RCM correction costs it: T_W alone gives exactly v_t
    const Eigen::Vector3d v_tip_W = s.g.R_EW.transpose() * pointVelocity(out.T_W * v_W, s.g.ET_E);
    EXPECT_LT((v_tip_W - v_W).norm(), 1e-9 * v_W.norm()) << "trial " << trial;
    EXPECT_TRUE(tau.allFinite());
  }
}

TEST(WeightedLaw, RaisingTheRcmWeightLowersTheRcmViolationMonotonically) {
  std::mt19937 rng = test::seededRng(16);
  Scene s;
  WeightedLaw law;
  InsertionLawOutput out;
  // a shallow tip with a lateral demand: the tasks conflict (the shaft at R cannot stay put
  // while the tip moves sideways without turning about R)
  s.at(s.pose(rng, 0.006, 0.2, Eigen::Vector3d::Zero()));
  const Eigen::Vector3d a_W = s.g.R_EW.transpose() * s.g.a_E;
  Eigen::Vector3d lateral = a_W.unitOrthogonal();
  const Eigen::Vector3d v_W = 0.003 * lateral;
  const Eigen::Vector3d p_ER = s.g.ER_E;  // the shaft point at R, flange frame
  double last = std::numeric_limits<double>::infinity();
  for (double w : {0.3, 1.0, 3.0, 10.0, 30.0, 100.0}) {
    s.cfg.weighted.w_rcm = w;
    law.compute(s.g, out);
    const Twist tau = out.tau_f + out.T_W * v_W;
    const Eigen::Vector3d v_R = pointVelocity(tau, p_ER);
    const double lateral_R = (v_R - s.g.a_E.dot(v_R) * s.g.a_E).norm();  // m/s, sliding at R
    std::printf("w_rcm %6.1f: lateral shaft velocity at R %.3g m/s\n", w, lateral_R);
    EXPECT_LT(lateral_R, last) << "w_rcm " << w;
    last = lateral_R;
  }
  // the task-priority law keeps that sliding at zero for the same demand
  TaskPriorityLaw tp;
  tp.compute(s.g, out);
  const Eigen::Vector3d v_R = pointVelocity(out.T_W * v_W, p_ER);
  EXPECT_LT((v_R - s.g.a_E.dot(v_R) * s.g.a_E).norm(), 1e-12);
}

TEST(InsertionLaw, FactoryAndNames) {
  ControllerConfig cfg;
  EXPECT_STREQ(makeInsertionLaw(cfg)->name(), "task_priority");
  cfg.method = ControlMethod::AugmentedJacobian;
  EXPECT_STREQ(makeInsertionLaw(cfg)->name(), "augmented_jacobian");
  cfg.method = ControlMethod::Weighted;
  EXPECT_STREQ(makeInsertionLaw(cfg)->name(), "weighted");
  EXPECT_STREQ(toString(ControlMethod::Weighted), "weighted");
}

TEST(InsertionLaw, DepthBlendIsAxialAtThePivotAndFullBeyondTwiceTheDepth) {
  EXPECT_EQ(insertionDepthBlend(0.0005, 0.001), 0.0);
  EXPECT_EQ(insertionDepthBlend(0.001, 0.001), 0.0);
  EXPECT_DOUBLE_EQ(insertionDepthBlend(0.0015, 0.001), 0.5);
  EXPECT_EQ(insertionDepthBlend(0.002, 0.001), 1.0);
  EXPECT_EQ(insertionDepthBlend(0.0, 0.0), 1.0);
}

}  // namespace
}  // namespace rcmsim::control
