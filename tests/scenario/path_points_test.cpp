#include "rcmsim/scenario/path_points.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rcmsim/scenario/scenario_error.hpp"
#include "rcmsim/control/trocar_frame.hpp"

namespace rcmsim::scenario {
namespace {

constexpr double kPi = 3.14159265358979323846;

Scenario helixScenario(double d, double r, double pitch, double turns, int ppt) {
  Scenario s;
  s.source = "helix";
  s.path.type = PathType::kHelix;
  s.path.helix = {d, r, pitch, turns, ppt};
  return s;
}

std::string keyOfError(const Scenario& s) {
  try {
    pathPointsTrocar(s);
  } catch (const ScenarioError& e) {
    return e.key();
  }
  return "(no error)";
}

TEST(ScenarioHelixPath, EntryLeadInAndTurnsFollowTheFormulas) {
  const double d = 0.008, r = 0.004, pitch = 0.003;
  const int ppt = 32;
  const std::vector<Eigen::Vector3d> p = pathPointsTrocar(helixScenario(d, r, pitch, 2.0, ppt));
  ASSERT_EQ(p.size(), 3u + 2u * ppt);
  EXPECT_TRUE(p[0].isZero(0.0));
  EXPECT_TRUE(p[1].isApprox(Eigen::Vector3d(0, 0, -d)));
  EXPECT_TRUE(p[2].isApprox(Eigen::Vector3d(r, 0, -d)));
  const double step = 2.0 * kPi / ppt;
  for (std::size_t k = 2; k < p.size(); ++k) {
    // on the cylinder of radius r
    EXPECT_NEAR(std::hypot(p[k].x(), p[k].y()), r, 1e-15);
    if (k > 2) {
      // equal angle steps of 2 pi / ppt and equal descents of pitch / ppt
      const Eigen::Vector2d a = p[k - 1].head<2>(), b = p[k].head<2>();
      EXPECT_NEAR(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)), step, 1e-12);
      EXPECT_NEAR(p[k - 1].z() - p[k].z(), pitch / ppt, 1e-15);
    }
    // one turn later: the same x, y and pitch lower
    if (k + ppt < p.size()) {
      EXPECT_NEAR((p[k + ppt] - p[k]).head<2>().norm(), 0.0, 1e-15);
      EXPECT_NEAR(p[k].z() - p[k + ppt].z(), pitch, 1e-15);
    }
  }
  // the last point after two full turns is back on +x, 2 pitches below the lead-in
  EXPECT_TRUE(p.back().isApprox(Eigen::Vector3d(r, 0, -d - 2 * pitch), 1e-12));
}

TEST(ScenarioHelixPath, FractionalTurnsEndAtTheRightAngle) {
  const double d = 0.005, r = 0.002, pitch = 0.004;
  const std::vector<Eigen::Vector3d> p = pathPointsTrocar(helixScenario(d, r, pitch, 1.5, 4));
  ASSERT_EQ(p.size(), 3u + 6u);
  EXPECT_NEAR(p.back().x(), -r, 1e-15);
  EXPECT_NEAR(p.back().y(), 0.0, 1e-15);
  EXPECT_NEAR(p.back().z(), -d - 1.5 * pitch, 1e-15);
}

TEST(ScenarioCirclePath, StaysAtTheEntryDepth) {
  Scenario s = helixScenario(0.006, 0.003, 0.01, 1.0, 16);
  s.path.type = PathType::kCircle;  // pitch is ignored
  const std::vector<Eigen::Vector3d> p = pathPointsTrocar(s);
  ASSERT_EQ(p.size(), 3u + 16u);
  for (std::size_t k = 1; k < p.size(); ++k) EXPECT_DOUBLE_EQ(p[k].z(), -0.006);
}

TEST(ScenarioPolylinePath, WorldPointsAreTheTrocarPointsMappedByTheTrocarFrame) {
  Scenario s;
  s.trocar.position = {0.5, 0.1, 0.2};
  s.trocar.normal = Eigen::Vector3d(0.2, -0.3, 1.0).normalized();
  s.path.points = {{0, 0, 0}, {0, 0, -0.01}, {0.003, -0.002, -0.02}};
  const std::vector<Eigen::Vector3d> p_W = pathPointsWorld(s);
  ASSERT_EQ(p_W.size(), 3u);
  EXPECT_TRUE(p_W[0].isApprox(s.trocar.position, 1e-15));
  // 10 mm straight in along the inward normal
  EXPECT_TRUE(p_W[1].isApprox(s.trocar.position - 0.01 * s.trocar.normal, 1e-14));
  // the third point's depth below the tissue plane and its distance are preserved
  EXPECT_NEAR(-(p_W[2] - s.trocar.position).dot(s.trocar.normal), 0.02, 1e-15);
  EXPECT_NEAR((p_W[2] - s.trocar.position).norm(), Eigen::Vector3d(0.003, -0.002, -0.02).norm(),
              1e-15);

  // the same points given in the world frame give the same trocar-frame polyline
  Scenario w = s;
  w.path.frame = PathFrame::kWorld;
  w.path.points = p_W;
  const std::vector<Eigen::Vector3d> p_R = pathPointsTrocar(w);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE((p_R[i] - s.path.points[i]).norm() < 1e-15);
}

TEST(ScenarioPolylinePath, ChecksNameThePoint) {
  Scenario s;
  s.path.points = {{0, 0, 0}, {0, 0, -0.01}};
  EXPECT_EQ(keyOfError(s), "(no error)");

  s.path.points = {{0, 0, 0}};
  EXPECT_EQ(keyOfError(s), "path.points");
  s.path.points = {{0, 0, 0}, {0, 0, 0}};
  EXPECT_EQ(keyOfError(s), "path.points[1]");
  s.path.points = {{0, 0, 0}, {0, 0, -0.01}, {0, 0, -0.01 + 1e-10}};
  EXPECT_EQ(keyOfError(s), "path.points[2]");
  // inside tolerance: the start may sit 1e-9 m above the tissue, not more
  s.path.points = {{0, 0, 1e-10}, {0, 0, -0.01}};
  EXPECT_EQ(keyOfError(s), "(no error)");
  s.path.points = {{0, 0, 1e-8}, {0, 0, -0.01}};
  EXPECT_EQ(keyOfError(s), "path.points[0]");
  // start tolerance 1e-6 m in the tissue plane
  s.path.points = {{5e-7, 0, 0}, {0, 0, -0.01}};
  EXPECT_EQ(keyOfError(s), "(no error)");
  s.path.points = {{2e-6, 0, 0}, {0, 0, -0.01}};
  EXPECT_EQ(keyOfError(s), "path.points[0]");
  // deeper than the tool is long
  s.path.points = {{0, 0, 0}, {0, 0, -0.25}};
  EXPECT_EQ(keyOfError(s), "path.points[1]");
  // world-frame points must be inside too
  s.path.frame = PathFrame::kWorld;
  s.path.points = {s.trocar.position, s.trocar.position + Eigen::Vector3d(0, 0, 0.01)};
  EXPECT_EQ(keyOfError(s), "path.points[1]");
}

}  // namespace
}  // namespace rcmsim::scenario
