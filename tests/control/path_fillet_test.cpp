#include "rcmsim/control/path_fillet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "rcmsim/control/path.hpp"

namespace rcmsim::control {
namespace {

TEST(PathFillet, NinetyDegreeCornerBecomesAnArcOfTheRadius) {
  const std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {0, 0, -0.01}, {0.01, 0, -0.01}};
  const double r = 0.002;
  const auto out = filletCorners(pts, r);
  ASSERT_GT(out.size(), 5u);
  EXPECT_EQ(out.front(), pts.front());
  EXPECT_EQ(out.back(), pts.back());
  // the arc's centre is (r, 0, -0.01 + r); every arc point lies on the circle
  const Eigen::Vector3d C(r, 0, -0.01 + r);
  int on_arc = 0;
  for (std::size_t i = 1; i + 1 < out.size(); ++i) {
    EXPECT_NEAR((out[i] - C).norm(), r, 1e-12) << i;
    ++on_arc;
  }
  EXPECT_GE(on_arc, 18);  // 90 deg at <= 5 deg per step
  // the arc length replaces 2 r of straight line by pi r / 2 (minus the chord approximation)
  const Path p(out);
  const double expected = 0.02 - 2 * r + 0.5 * M_PI * r;
  EXPECT_NEAR(p.length(), expected, 2e-6);
  EXPECT_LT(p.length(), expected);
}

TEST(PathFillet, TangentsTurnByAtMostTheStepAngle) {
  const unsigned seed = 1234;
  SCOPED_TRACE(seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  std::vector<Eigen::Vector3d> pts = {Eigen::Vector3d::Zero()};
  for (int i = 0; i < 12; ++i) pts.push_back(pts.back() + Eigen::Vector3d(u(rng), u(rng), -0.005 + 0.3 * u(rng)));
  const double step = 0.087;
  const auto out = filletCorners(pts, 0.003, step);
  for (std::size_t i = 1; i + 1 < out.size(); ++i) {
    const Eigen::Vector3d a = (out[i] - out[i - 1]).normalized(), b = (out[i + 1] - out[i]).normalized();
    EXPECT_LE(std::acos(std::clamp(a.dot(b), -1.0, 1.0)), step + 1e-9) << i;
    EXPECT_GT((out[i + 1] - out[i]).norm(), 1e-9);
  }
}

TEST(PathFillet, ShortSegmentsCapTheTangentLength) {
  // a 1 mm segment between two corners cannot hold two 5 mm fillets: each uses half of it
  const std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {0, 0, -0.01}, {0.001, 0, -0.01}, {0.001, 0, -0.02}};
  const auto out = filletCorners(pts, 0.005);
  EXPECT_NO_THROW(Path{out});
  for (const auto& p : out) EXPECT_LE(p.x(), 0.001 + 1e-12);
}

TEST(PathFillet, ZeroRadiusAndStraightLinesAreUnchanged) {
  const std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {0, 0, -0.01}, {0.01, 0, -0.01}};
  EXPECT_EQ(filletCorners(pts, 0.0), pts);
  const std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {0, 0, -0.01}, {0, 0, -0.02}};
  EXPECT_EQ(filletCorners(line, 0.002), line);
  EXPECT_THROW(filletCorners(pts, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace rcmsim::control
