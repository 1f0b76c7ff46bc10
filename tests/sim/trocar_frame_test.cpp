#include "rcmsim/sim/trocar_frame.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace rcmsim::sim {
namespace {

TEST(TrocarFrame, VerticalNormalGivesWorldAxes) {
  const Eigen::Isometry3d X =
      trocarFrameInWorld(Eigen::Vector3d(0.55, 0, 0.25), Eigen::Vector3d(0, 0, 2));
  EXPECT_LT((X.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_LT((X.translation() - Eigen::Vector3d(0.55, 0, 0.25)).norm(), 1e-15);
}

TEST(TrocarFrame, TiltedNormalKeepsXInTheXzPlane) {
  // normal tilted 30 deg towards +x: x-axis = (cos 30, 0, -sin 30) by hand
  const double t = 30.0 * M_PI / 180.0;
  const Eigen::Isometry3d X =
      trocarFrameInWorld(Eigen::Vector3d::Zero(), Eigen::Vector3d(std::sin(t), 0, std::cos(t)));
  EXPECT_LT((X.linear().col(0) - Eigen::Vector3d(std::cos(t), 0, -std::sin(t))).norm(), 1e-15);
  EXPECT_LT((X.linear().col(1) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-15);
}

TEST(TrocarFrame, NormalAlongWorldXFallsBackToWorldY) {
  const Eigen::Isometry3d X =
      trocarFrameInWorld(Eigen::Vector3d::Zero(), Eigen::Vector3d(-1, 0, 0));
  EXPECT_LT((X.linear().col(0) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-15);
  EXPECT_LT((X.linear().col(2) - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-15);
  EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-15);
}

TEST(TrocarFrame, RandomNormalsGiveProperRotations) {
  const unsigned seed = 4242u;
  std::printf("  seed %u\n", seed);
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int n = 0; n < 200; ++n) {
    const Eigen::Vector3d v(g(rng), g(rng), g(rng));
    const Eigen::Matrix3d R = trocarFrameInWorld(Eigen::Vector3d::Zero(), v).linear();
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    EXPECT_LT((R.col(2) - v.normalized()).norm(), 1e-15);
    // the projected world x lies in span(e_x, n): orthogonal to n x e_x, positive along e_x
    EXPECT_NEAR(R.col(0).dot(R.col(2).cross(Eigen::Vector3d::UnitX()).normalized()), 0.0, 1e-14);
    EXPECT_GT(R.col(0).x(), 0.0);
  }
}

TEST(TrocarFrame, RejectsZeroAndNonFiniteNormals) {
  EXPECT_THROW(trocarFrameInWorld(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()),
               std::invalid_argument);
  EXPECT_THROW(trocarFrameInWorld(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, std::nan(""), 1)),
               std::invalid_argument);
}

}  // namespace
}  // namespace rcmsim::sim
