#include "rcmsim/control/trocar_frame.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <random>

namespace rcmsim::control {
namespace {

constexpr double kTol = 1e-12;

TEST(ScenarioTrocarFrame, UpwardNormalGivesTheWorldAxes) {
  const Eigen::Isometry3d X_WR = trocarFrameWorld({0.55, 0.0, 0.25}, {0, 0, 1});
  EXPECT_TRUE(X_WR.linear().isApprox(Eigen::Matrix3d::Identity(), kTol));
  EXPECT_TRUE(X_WR.translation().isApprox(Eigen::Vector3d(0.55, 0.0, 0.25), kTol));
  // a point 10 mm inside the body lies 10 mm below the incision point
  EXPECT_TRUE((X_WR * Eigen::Vector3d(0, 0, -0.01)).isApprox(Eigen::Vector3d(0.55, 0, 0.24), kTol));
}

TEST(ScenarioTrocarFrame, TiltedNormalProjectsWorldX) {
  // normal 30 deg from +z towards -x: the projected world x is (cos 30, 0, sin 30) by hand
  const double c = std::sqrt(3.0) / 2.0;
  const Eigen::Isometry3d X_WR = trocarFrameWorld(Eigen::Vector3d::Zero(), {-0.5, 0.0, c});
  EXPECT_TRUE(X_WR.linear().col(0).isApprox(Eigen::Vector3d(c, 0.0, 0.5), kTol));
  EXPECT_TRUE(X_WR.linear().col(1).isApprox(Eigen::Vector3d(0.0, 1.0, 0.0), kTol));
  EXPECT_TRUE(X_WR.linear().col(2).isApprox(Eigen::Vector3d(-0.5, 0.0, c), kTol));
}

TEST(ScenarioTrocarFrame, NormalAlongWorldXUsesWorldY) {
  const Eigen::Isometry3d A = trocarFrameWorld(Eigen::Vector3d::Zero(), {2.0, 0.0, 0.0});
  EXPECT_TRUE(A.linear().col(0).isApprox(Eigen::Vector3d::UnitY(), kTol));
  EXPECT_TRUE(A.linear().col(1).isApprox(Eigen::Vector3d::UnitZ(), kTol));  // x_R = y, z_R = x
  const Eigen::Isometry3d B = trocarFrameWorld(Eigen::Vector3d::Zero(), {-1.0, 0.0, 0.0});
  EXPECT_TRUE(B.linear().col(0).isApprox(Eigen::Vector3d::UnitY(), kTol));
  EXPECT_TRUE(B.linear().col(1).isApprox(-Eigen::Vector3d::UnitZ(), kTol));
}

TEST(ScenarioTrocarFrame, RandomNormalsGiveARightHandedFrameWithXInTheWorldXNormalPlane) {
  const unsigned seed = 20240611u;
  std::cout << "seed " << seed << "\n";
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d n(g(rng), g(rng), g(rng));
    const Eigen::Vector3d p(g(rng), g(rng), g(rng));
    const Eigen::Isometry3d X_WR = trocarFrameWorld(p, n);
    const Eigen::Matrix3d R = X_WR.linear();
    EXPECT_TRUE((R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    EXPECT_TRUE(R.col(2).isApprox(n.normalized(), 1e-12));
    // x_R lies in the plane of world x and the normal, on the side of +x
    EXPECT_NEAR(Eigen::Vector3d::UnitX().cross(n).dot(R.col(0)), 0.0, 1e-12);
    EXPECT_GT(R.col(0).x(), 0.0);
    // scaling the normal changes nothing
    EXPECT_TRUE(trocarFrameWorld(p, 3.7 * n).linear().isApprox(R, 1e-12));
  }
}

TEST(ScenarioTrocarFrame, ZeroOrNonFiniteNormalThrows) {
  EXPECT_THROW(trocarFrameWorld(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()),
               std::invalid_argument);
  EXPECT_THROW(trocarFrameWorld(Eigen::Vector3d::Zero(), {0.0, std::nan(""), 1.0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace rcmsim::control
