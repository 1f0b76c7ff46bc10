#include "rcmsim/control/corner_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rcmsim::control {
namespace {

// a point moving at speed v along CornerPlan::direction() through the vertices of `path`,
// integrated at dt; returns the largest distance to the polyline and the time spent turning
struct Traverse {
  double max_cut{0.0};
  double turning_time{0.0};
  bool reached_end{false};
};
Traverse traverse(const Path& path, double v, double w, double dt) {
  CornerPlan plan(path);
  PathCursor cursor;
  Eigen::Vector3d p = path.point(0);
  Traverse r;
  for (int k = 0; k < 5000000; ++k) {
    PathProjection pr;
    path.projectWindowed(p, cursor, 16, 1.0, pr, true);
    if (pr.s >= path.length() - 1e-9) {
      r.reached_end = true;
      break;
    }
    const Eigen::Vector3d K = plan.direction(pr, w);
    if (plan.windowVertex() != CornerPlan::kNone) r.turning_time += dt;
    p += v * dt * K;
    plan.advance(v * dt);
    r.max_cut = std::max(r.max_cut, path.distanceTo(p));
  }
  return r;
}

TEST(CornerPlan, TheTurnCutsTheVertexByThePlannedAmount) {
  // a 90-degree corner between two 5 mm legs
  const Path path(
      {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, -0.005), Eigen::Vector3d(0.005, 0, -0.005)});
  const double v = 0.003, u = 0.45, tol = 2e-6;
  const double dK = std::sqrt(2.0);
  const double sigma_c = CornerPlan::cornerScale(u, v, dK, tol, 0.45 * 0.005);
  // the tolerance binds here: sigma_c = sqrt(8 tol / (v dK u))
  EXPECT_NEAR(sigma_c, std::sqrt(8.0 * tol / (v * dK * u)), 1e-15);
  const double w = CornerPlan::windowHalfLength(sigma_c, u, v);
  const Traverse t = traverse(path, sigma_c * v, w, 1e-4);
  std::printf("sigma_c %.4f, window %.3g m, cut %.3g m (tolerance %.3g), turning %.4f s (T %.4f)\n",
              sigma_c, w, t.max_cut, tol, t.turning_time, sigma_c * u);
  ASSERT_TRUE(t.reached_end);
  // a turn linear in time passes the vertex at |dv| T / 8 = tol (the planned bound); that point
  // lies on the corner's bisector, cos(theta / 2) = cos(45 deg) of it from each leg
  // (to the integration step: the window opens on the first step within w of the vertex)
  EXPECT_NEAR(t.max_cut, tol * std::cos(M_PI / 4.0), 0.03 * tol);
  // the turn takes at least the time the limits ask for, T = sigma_c u
  EXPECT_NEAR(t.turning_time, sigma_c * u, 2e-4);
}

// the tip runs 3 windows inside the corner: its projection passes onto the second leg before
// it comes within w of the vertex, and the window must open there instead of being skipped.
// Runs that case on `plan`; returns the largest step of the direction (and the last direction)
double largestDirectionStepInsideTheCorner(CornerPlan& plan, const Path& path, bool& turned,
                                           Eigen::Vector3d* K_last = nullptr) {
  const double v = 3e-4, w = 5e-6, dt = 1e-4;
  PathCursor cursor;
  Eigen::Vector3d p(3.0 * w, 0.0, 0.0);
  Eigen::Vector3d K_prev = path.tangent(0);
  double largest_step = 0.0;
  turned = false;
  for (int k = 0; k < 200000 && p.x() < 0.004; ++k) {
    PathProjection pr;
    path.projectWindowed(p, cursor, 16, 1.0, pr, true);
    const Eigen::Vector3d K = plan.direction(pr, w);
    largest_step = std::max(largest_step, (K - K_prev).norm());
    turned = turned || plan.windowVertex() == 1;
    K_prev = K;
    p += v * dt * K;
    plan.advance(v * dt);
  }
  if (K_last != nullptr) *K_last = K_prev;
  return largest_step;
}

TEST(CornerPlan, ATipInsideTheCornerStillTurnsGradually) {
  const Path path(
      {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, -0.005), Eigen::Vector3d(0.005, 0, -0.005)});
  CornerPlan plan(path);
  bool turned = false;
  Eigen::Vector3d K_last = Eigen::Vector3d::Zero();
  const double largest_step = largestDirectionStepInsideTheCorner(plan, path, turned, &K_last);
  EXPECT_TRUE(turned);
  // the planned step of the direction is |K2 - K1| v dt / (2 w); a skipped window would jump by
  // |K2 - K1| = 1.41 in one step
  const double v = 3e-4, w = 5e-6, dt = 1e-4;
  const double planned = std::sqrt(2.0) * v * dt / (2.0 * w);
  EXPECT_LE(largest_step, 1.001 * planned);
  EXPECT_NEAR(K_last.x(), 1.0, 1e-12);  // on along the second leg
}

TEST(CornerPlan, AResetPlanIsAFreshPlan) {
  // the same corner run twice on one plan, reset in between: the second run turns as gradually
  // as the first (a plan that remembered the vertex it had turned through would jump by
  // |K2 - K1| = 1.41 at it), and the state after reset() is that of a new plan
  const Path path(
      {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, -0.005), Eigen::Vector3d(0.005, 0, -0.005)});
  CornerPlan plan(path);
  bool turned = false;
  const double first = largestDirectionStepInsideTheCorner(plan, path, turned);
  ASSERT_TRUE(turned);
  EXPECT_NE(plan.state().handled_vertex, CornerPlan::State{}.handled_vertex);  // it did change
  plan.reset();
  const CornerPlan::State& s = plan.state();
  const CornerPlan::State fresh{};
  EXPECT_EQ(s.window_vertex, fresh.window_vertex);
  EXPECT_EQ(s.window_w, fresh.window_w);
  EXPECT_EQ(s.lambda, fresh.lambda);
  EXPECT_EQ(s.planned_vertex, fresh.planned_vertex);
  EXPECT_EQ(s.planned_w, fresh.planned_w);
  EXPECT_EQ(s.handled_vertex, fresh.handled_vertex);
  const double second = largestDirectionStepInsideTheCorner(plan, path, turned);
  EXPECT_TRUE(turned);
  EXPECT_EQ(second, first);
  EXPECT_LT(second, 0.01);
}

TEST(CornerPlan, WithoutAWindowThePolylineIsFollowedExactly) {
  const Path path(
      {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, -0.005), Eigen::Vector3d(0.005, 0, -0.005)});
  const Traverse t = traverse(path, 0.003, 0.0, 1e-5);
  ASSERT_TRUE(t.reached_end);
  EXPECT_LT(t.max_cut, 0.003 * 1e-5);  // one integration step past the vertex at most
  EXPECT_EQ(t.turning_time, 0.0);
}

TEST(CornerPlan, WindowsFitTheSegments) {
  const Path path({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, -0.004),
                   Eigen::Vector3d(0.001, 0, -0.004), Eigen::Vector3d(0.001, 0, -0.01)});
  const CornerPlan plan(path);
  EXPECT_DOUBLE_EQ(plan.maxWindow(1), 0.45 * 0.001);
  EXPECT_DOUBLE_EQ(plan.maxWindow(2), 0.45 * 0.001);
  EXPECT_EQ(plan.maxWindow(0), 0.0);  // the ends have no window
  EXPECT_EQ(plan.maxWindow(3), 0.0);
  // a window bound by its length: sigma_c = sqrt(2 w_max / (v u))
  EXPECT_NEAR(CornerPlan::cornerScale(10.0, 0.003, 1.0, 1.0, 4.5e-4),
              std::sqrt(2.0 * 4.5e-4 / (0.003 * 10.0)), 1e-15);
  // a straight vertex needs no slowing down
  EXPECT_EQ(CornerPlan::cornerScale(0.0, 0.003, 0.0, 2e-6, 1e-3), 1.0);
}

TEST(CornerPlan, BrakingTargetIsTheConstantDecelerationProfile) {
  // from sigma_c = 0.1 at D = 0, braking at r = 5 1/s from v = 3 mm/s
  EXPECT_DOUBLE_EQ(CornerPlan::brakingTarget(0.1, 0.0, 5.0, 0.003), 0.1);
  EXPECT_DOUBLE_EQ(CornerPlan::brakingTarget(0.1, -1.0, 5.0, 0.003), 0.1);
  const double D = 1e-4;
  EXPECT_NEAR(CornerPlan::brakingTarget(0.1, D, 5.0, 0.003),
              std::sqrt(0.01 + 2.0 * 5.0 * D / 0.003), 1e-15);
  EXPECT_EQ(CornerPlan::brakingTarget(0.1, 1.0, 5.0, 0.003), 1.0);
}

}  // namespace
}  // namespace rcmsim::control
