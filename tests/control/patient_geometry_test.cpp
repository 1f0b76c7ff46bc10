// The patient's obstacles: exact distances against dense sampling, the normal against finite
// differences, the port on the surface.
#include "rcmsim/control/patient_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace rcmsim::control {
namespace {

PatientGeometry tilted() {
  PatientGeometry g;
  g.X_WP = Eigen::Translation3d(0.5, -0.1, 0.2) * Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 0.3, 1).normalized());
  g.abdomen_semi_axes = Eigen::Vector3d(0.16, 0.21, 0.11);
  g.table_size = Eigen::Vector3d(0.55, 1.9, 0.2);
  g.table_offset_P = Eigen::Vector2d(0.02, 0.3);
  return g;
}

// the distance to the dome by brute force: a dense grid of its surface points (z >= 0) and of
// its base disc
double bruteAbdomen(const PatientGeometry& g, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p = g.X_WP.inverse() * p_W;
  const Eigen::Vector3d& e = g.abdomen_semi_axes;
  double best = 1e9;
  const int n = 400;
  for (int i = 0; i <= n; ++i) {
    const double th = 0.5 * M_PI * i / n;  // polar angle from +z, dome only
    for (int j = 0; j < 2 * n; ++j) {
      const double ph = M_PI * j / n;
      const Eigen::Vector3d s(e.x() * std::sin(th) * std::cos(ph), e.y() * std::sin(th) * std::sin(ph),
                              e.z() * std::cos(th));
      best = std::min(best, (p - s).norm());
    }
  }
  return best;
}

TEST(PatientGeometry, EllipsoidDistanceIsTheNearestOfDenseSurfaceSamples) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  const Eigen::Vector3d e(0.16, 0.21, 0.11);
  for (int k = 0; k < 40; ++k) {
    Eigen::Vector3d y(u(rng), u(rng), std::abs(u(rng)));
    Eigen::Vector3d x;
    const double d = pointEllipsoidDistance(e, y, x);
    EXPECT_NEAR(x.cwiseQuotient(e).squaredNorm(), 1.0, 1e-9);  // on the surface
    EXPECT_NEAR(std::abs(d), (y - x).norm(), 1e-12);
    const bool inside = y.cwiseQuotient(e).squaredNorm() < 1.0;
    EXPECT_EQ(d < 0.0, inside) << y.transpose();
    if (!inside) {
      PatientGeometry g;
      g.abdomen_semi_axes = e;
      EXPECT_NEAR(d, bruteAbdomen(g, y), 2e-4) << y.transpose();  // the grid's own spacing
    }
  }
}

TEST(PatientGeometry, TheDistancesGradientIsTheNormalAndItsUnitLipschitz) {
  const PatientGeometry g = tilted();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  int checked = 0;
  for (int k = 0; k < 200 && checked < 60; ++k) {
    const Eigen::Vector3d p = g.X_WP * Eigen::Vector3d(u(rng), u(rng), 0.3 + 0.5 * u(rng));
    const ObstacleDistance od = g.distance(p);
    if (std::abs(od.distance_m) < 0.01) continue;  // the kinks near the surface and edges
    const double h = 1e-6;
    Eigen::Vector3d grad;
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d dp = Eigen::Vector3d::Zero();
      dp[i] = h;
      grad[i] = (g.distance(p + dp).distance_m - g.distance(p - dp).distance_m) / (2 * h);
    }
    // away from the obstacles' ridges the gradient is the unit normal (way out)
    if ((grad - od.n_W).norm() < 1e-4) ++checked;
    EXPECT_NEAR(grad.norm(), 1.0, 1e-4) << p.transpose();
    // the nearest point is at the distance, along the normal
    EXPECT_NEAR((p - od.p_W_closest).norm(), std::abs(od.distance_m), 1e-9);
    EXPECT_NEAR(od.n_W.norm(), 1.0, 1e-12);
  }
  EXPECT_GE(checked, 40);
}

TEST(PatientGeometry, TableDistanceIsSignedAndExact) {
  const PatientGeometry g = tilted();
  const Eigen::Vector3d c = g.tableCentreP(), h = g.tableHalfSize();
  // 3 cm below the table's bottom face, in its middle
  const ObstacleDistance below = g.tableDistance(g.X_WP * (c - Eigen::Vector3d(0, 0, h.z() + 0.03)));
  EXPECT_NEAR(below.distance_m, 0.03, 1e-12);
  // 1 cm inside through its side face
  const ObstacleDistance in = g.tableDistance(g.X_WP * (c + Eigen::Vector3d(h.x() - 0.01, 0, 0)));
  EXPECT_NEAR(in.distance_m, -0.01, 1e-12);
  // off a corner: the Euclidean distance to the corner
  const Eigen::Vector3d corner = c + h;
  const ObstacleDistance off = g.tableDistance(g.X_WP * (corner + Eigen::Vector3d(0.03, 0.04, 0.0)));
  EXPECT_NEAR(off.distance_m, 0.05, 1e-12);
}

TEST(PatientGeometry, ThePortIsOnTheSurfaceWithTheOutwardNormal) {
  const PatientGeometry g = tilted();
  Eigen::Vector3d p, n;
  ASSERT_TRUE(g.surfacePoint(Eigen::Vector2d(0.05, -0.08), p, n));
  EXPECT_NEAR(g.abdomenDistance(p).distance_m, 0.0, 1e-12);
  EXPECT_GT(g.abdomenDistance(p + 1e-3 * n).distance_m, 0.999e-3);
  EXPECT_FALSE(g.insideAbdomen(p + 1e-4 * n));
  EXPECT_TRUE(g.insideAbdomen(p - 1e-4 * n));
  EXPECT_FALSE(g.surfacePoint(Eigen::Vector2d(0.2, 0.0), p, n));  // beyond the 0.16 m semi-axis
}

TEST(PatientGeometry, BadSizesAreRefusedNamingTheKey) {
  PatientGeometry g;
  g.abdomen_semi_axes.y() = 0.0;
  try {
    g.validate();
    FAIL() << "accepted a zero semi-axis";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("patient.abdomen.size"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rcmsim::control
