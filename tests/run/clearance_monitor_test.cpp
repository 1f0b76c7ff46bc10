// sim::ClearanceMonitor against brute force: over random arm configurations, its nearest pair is
// the nearest of every collision-mesh vertex of the arm (the bounds never skip a nearer point),
// and the pair it gives is a real pair at that distance.
#include "rcmsim/sim/clearance_monitor.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "rcmsim/run/robot_setup.hpp"
#include "rcmsim/run/simulation_setup.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"
#include "rcmsim/sim/world_layout.hpp"

namespace rcmsim::sim {
namespace {

TEST(ClearanceMonitor, ItsNearestPairIsTheNearestMeshVertexOfTheArm) {
  const scenario::Scenario s = scenario::loadScenario(RCMSIM_SCENARIO_DIR "/abdomen_close.yaml");
  const run::RobotSetup r = run::setupRobot(s, RCMSIM_MODEL_DIR);
  const MjModelPtr m = run::loadScenarioWorld(std::string(RCMSIM_MODEL_DIR) + "/world.xml.in", s, r);
  const WorldLayout L = resolveWorldLayout(m.get());
  const control::PatientGeometry g = scenario::patientGeometry(s);
  ClearanceMonitor monitor(m.get(), L, g, s.patient.port_exclusion);
  MjDataPtr d = makeData(m.get());
  std::mt19937 rng(5);
  int mesh_nearest = 0;
  for (int trial = 0; trial < 60; ++trial) {
    // a configuration near the start, 0.6 rad each way
    control::JointVector q = r.initial_q;
    std::uniform_real_distribution<double> u(-0.6, 0.6);
    for (int i = 0; i < q.size(); ++i) {
      const auto& j = r.arm.joints[i];
      q[i] = std::clamp(q[i] + u(rng), j.q_min, j.q_max);
    }
    ClearanceMeasurement c;
    monitor.measure(q, s.trocar.position, c);
    // brute force: every vertex of every mesh geom of the arm's bodies
    for (int i = 0; i < L.dof; ++i) d->qpos[L.arm_qpos[i]] = q[i];
    mj_kinematics(m.get(), d.get());
    double best = std::numeric_limits<double>::infinity();
    for (int geom = 0; geom < m->ngeom; ++geom) {
      if (m->geom_type[geom] != mjGEOM_MESH || m->geom_group[geom] != 3) continue;
      const int mesh = m->geom_dataid[geom];
      Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * geom);
      Eigen::Map<const Eigen::Matrix<mjtNum, 3, 1>> t(d->geom_xpos + 3 * geom);
      for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
        const float* p = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + v);
        const Eigen::Vector3d p_W = R * Eigen::Vector3d(p[0], p[1], p[2]) + t;
        best = std::min(best, g.distance(p_W).distance_m);
      }
    }
    const ClearanceSample& a = c.nearest_arm;
    ASSERT_TRUE(std::isfinite(a.distance_m));
    // the monitor's sets hold every such vertex (and the flange): never farther than them
    EXPECT_LE(a.distance_m, best + 1e-12) << trial;
    const std::string part = monitor.partNames()[static_cast<std::size_t>(a.part)];
    if (part != "flange") {
      EXPECT_NEAR(a.distance_m, best, 1e-12) << trial << " " << part;
      ++mesh_nearest;
    }
    // the pair is real: the obstacle's point on its surface, at that distance from the arm's
    EXPECT_NEAR((a.p_W_part - a.p_W_body).norm(), std::abs(a.distance_m), 1e-9);
    EXPECT_NEAR(g.distance(a.p_W_body).distance_m, 0.0, 1e-9);
    // all parts, the tool's shaft included, can only be nearer
    EXPECT_LE(c.nearest.distance_m, a.distance_m + 1e-15);
  }
  EXPECT_GE(mesh_nearest, 20);
}

}  // namespace
}  // namespace rcmsim::sim
