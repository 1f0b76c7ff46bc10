#include "rcmsim/control/path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "control_test_support.hpp"

namespace rcmsim::control {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string buildError(std::vector<Eigen::Vector3d> pts) {
  try {
    Path p(std::move(pts));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Path, RejectsBadInputWithClearMessage) {
  EXPECT_EQ(buildError({}), "path: expected at least 2 distinct points, got 0");
  EXPECT_EQ(buildError({{0, 0, 0}}), "path: expected at least 2 distinct points, got 1");
  const std::string rep = buildError({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 0, 0}});
  EXPECT_NE(rep.find("path: segment 1 (points 1 and 2) has length 0 m"), std::string::npos) << rep;
  EXPECT_NE(buildError({{0, 0, 0}, {0, 0, 0}}).find("segment 0"), std::string::npos);
  EXPECT_EQ(buildError({{0, 0, 0}, {NAN, 0, 0}}), "path: point 1 is not finite");
}

TEST(Path, LengthAndArcLength) {
  const Path p({{0, 0, 0}, {0.003, 0, 0}, {0.003, 0.004, 0}});
  EXPECT_EQ(p.segmentCount(), 2u);
  EXPECT_NEAR(p.length(), 0.007, 1e-16);
  EXPECT_NEAR(p.arcLengthAt(1), 0.003, 1e-16);
  EXPECT_NEAR(p.distanceTo({0.001, -0.002, 0}), 0.002, 1e-16);
  EXPECT_NEAR(p.distanceTo({0.006, 0.008, 0}), 0.005, 1e-15);  // beyond the end: 3-4-5
}

// circle of radius rho in the xy plane, n segments
std::vector<Eigen::Vector3d> circle(double rho, int n) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i <= n; ++i) {
    const double th = 2.0 * kPi * i / n;
    pts.emplace_back(rho * std::cos(th), rho * std::sin(th), 0.0);
  }
  return pts;
}

TEST(Path, CircleProjectionTangentAndCurvature) {
  const double rho = 0.05;
  const int n = 400;
  const Path path(circle(rho, n));
  auto rng = test::seededRng(401);
  std::uniform_real_distribution<double> angle(0.1, 2.0 * kPi - 0.1), off(-0.004, 0.004);
  const double dth = 2.0 * kPi / n;
  for (int trial = 0; trial < 100; ++trial) {
    const double th = angle(rng), delta = off(rng);
    const Eigen::Vector3d radial(std::cos(th), std::sin(th), 0.0);
    const Eigen::Vector3d p = (rho + delta) * radial;
    PathProjection pr;
    path.projectGlobal(p, pr);
    // distance to the chord polygon differs from |delta| by at most the chord sag
    EXPECT_NEAR(pr.distance, std::abs(delta), (rho + 0.004) * dth * dth / 8.0 + 1e-12);
    // the segment spanning th; outside the polygon a tie at a vertex goes to the next one
    const auto k = static_cast<std::size_t>(th / dth);
    EXPECT_TRUE(pr.segment == k || (delta > 0.0 && pr.segment == k + 1)) << pr.segment << " vs " << k;
    EXPECT_LT(std::abs(pr.K_s.dot(radial)), dth);  // tangent orthogonal to the radius
    EXPECT_GT(pr.K_s.dot(Eigen::Vector3d(-radial.y(), radial.x(), 0)), 0.999);  // counter-clockwise
    // |C| = 1/rho, and C x K_s = dK/ds points to the centre
    EXPECT_NEAR(pr.curvature * rho, 1.0, 1e-4);
    EXPECT_NEAR(pr.C.cross(pr.K_s).dot(-radial) * rho, 1.0, 1e-3);
    EXPECT_NEAR(pr.s, rho * th, rho * dth);
  }
}

TEST(Path, HelixCurvature) {
  // helix (r cos t, r sin t, c t): curvature r/(r^2 + c^2), binormal (c sin t, -c cos t, r)/|.|
  const double r = 0.03, c = 0.01;
  std::vector<Eigen::Vector3d> pts;
  const int n = 2000;
  const double t_end = 4.0 * kPi;
  for (int i = 0; i <= n; ++i) {
    const double t = t_end * i / n;
    pts.emplace_back(r * std::cos(t), r * std::sin(t), c * t);
  }
  const Path path(pts);
  const double kappa = r / (r * r + c * c);
  const double hyp = std::sqrt(r * r + c * c);
  for (int k = 1; k < n - 1; k += 37) {
    PathProjection pr;
    const double t = t_end * (k + 0.5) / n;
    const Eigen::Vector3d on_path(r * std::cos(t), r * std::sin(t), c * t);
    path.projectOnSegment(on_path, static_cast<std::size_t>(k), pr);
    const Eigen::Vector3d b(c * std::sin(t) / hyp, -c * std::cos(t) / hyp, r / hyp);
    const Eigen::Vector3d normal(-std::cos(t), -std::sin(t), 0.0);
    EXPECT_NEAR(pr.curvature / kappa, 1.0, 1e-4) << "segment " << k;
    EXPECT_LT((pr.C / kappa - b).norm(), 1e-3) << "segment " << k;
    EXPECT_LT((pr.C.cross(pr.K_s) / kappa - normal).norm(), 1e-3) << "segment " << k;
  }
}

TEST(Path, StraightPathAndEndsHaveFiniteCurvature) {
  const Path path({{0, 0, 0}, {0.01, 0, 0}, {0.02, 0, 0}, {0.03, 0, 0}});
  for (std::size_t k = 0; k < path.segmentCount(); ++k) {
    PathProjection pr;
    path.projectOnSegment({0.005, 0.001, 0}, k, pr);
    EXPECT_TRUE(pr.C.allFinite());
    EXPECT_EQ(pr.curvature, 0.0);
  }
  const Path two({{0, 0, 0}, {0.01, 0, 0}});
  PathProjection pr;
  two.projectOnSegment({0.02, 0, 0}, 0, pr);
  EXPECT_TRUE(pr.C.allFinite());
}

TEST(Path, WindowSearchEqualsGlobalSearchAlongThePath) {
  // helix, 3 turns, 0.5 mm segments; points move forward along it with 1 mm noise
  const double r = 0.03, c = 0.01;
  std::vector<Eigen::Vector3d> pts;
  const int n = 3000;
  const double t_end = 6.0 * kPi;
  for (int i = 0; i <= n; ++i) {
    const double t = t_end * i / n;
    pts.emplace_back(r * std::cos(t), r * std::sin(t), c * t);
  }
  const Path path(pts);
  auto rng = test::seededRng(402);
  std::uniform_real_distribution<double> step(0.0, 3.0 * t_end / n);
  PathCursor cursor;
  int checked = 0;
  for (double t = 0.0; t < t_end; t += step(rng)) {
    // up to 1 mm off the helix, orthogonal to its tangent (so that the nearest point moves on)
    const Eigen::Vector3d tangent = Eigen::Vector3d(-r * std::sin(t), r * std::cos(t), c).normalized();
    Eigen::Vector3d off = test::randomVector(rng, 0.001);
    off -= off.dot(tangent) * tangent;
    const Eigen::Vector3d p = Eigen::Vector3d(r * std::cos(t), r * std::sin(t), c * t) + off;
    PathProjection win, glob;
    path.projectWindowed(p, cursor, 16, 0.005, win);
    path.projectGlobal(p, glob);
    ASSERT_EQ(win.segment, glob.segment) << "t " << t;
    ASSERT_EQ(win.distance, glob.distance);
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(Path, WindowFallsBackToGlobalSearchAfterALargeJump) {
  // from the start, a point three quarters along the circle
  const Path path(circle(0.05, 400));
  PathCursor cursor;
  const double th = 1.5 * kPi;
  const Eigen::Vector3d p(0.051 * std::cos(th), 0.051 * std::sin(th), 0.0);
  PathProjection win, glob;
  path.projectWindowed(p, cursor, 16, 0.005, win);
  path.projectGlobal(p, glob);
  EXPECT_EQ(win.segment, glob.segment);
  EXPECT_EQ(cursor.segment, glob.segment);
  EXPECT_NEAR(cursor.s_max, glob.s, 1e-15);
}

TEST(Path, WindowNeverGoesBack) {
  const Path path(circle(0.05, 400));
  PathCursor cursor;
  cursor.segment = 100;
  cursor.s_max = path.arcLengthAt(100) + 0.0001;
  PathProjection pr;
  // a point two segments behind the cursor, within the jump distance: no global search
  path.projectWindowed(path.point(98) + Eigen::Vector3d(0, 0, 1e-4), cursor, 16, 0.005, pr);
  EXPECT_EQ(pr.segment, 100u);
  EXPECT_EQ(pr.t, 0.0);
  EXPECT_EQ(cursor.segment, 100u);
  EXPECT_NEAR(cursor.s_max, path.arcLengthAt(100) + 0.0001, 1e-15);
}

}  // namespace
}  // namespace rcmsim::control
