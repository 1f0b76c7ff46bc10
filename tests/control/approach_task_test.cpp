#include "rcmsim/control/approach_task.hpp"

#include <gtest/gtest.h>

#include "control_test_support.hpp"
#include "rcmsim/control/alignment_task.hpp"
#include "rcmsim/control/control_stack.hpp"
#include "rcmsim/control/kinematic_plant.hpp"

namespace rcmsim::control {
namespace {

TEST(ApproachTask, TipMovesAtGainTimesTR) {
  auto rng = test::seededRng(201);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Vector3d TR = test::randomVector(rng, 0.1);
    const Eigen::Vector3d ET = test::randomVector(rng, 0.3);
    const Twist tau = ApproachTask::twist(TR, 0.3);
    const Eigen::Vector3d v_T = tau.head<3>() + tau.tail<3>().cross(ET);  // tip velocity
    EXPECT_LT((v_T - 0.3 * TR).norm(), 1e-15);
  }
}

TEST(ApproachTask, EntryAlignmentPivotsAboutRAndTurnsTheAxisTowardsTheEntry) {
  auto rng = test::seededRng(202);
  for (int trial = 0; trial < 20; ++trial) {
    // an aligned tool: a along ER
    const Eigen::Vector3d a = test::randomUnit(rng);
    const Eigen::Vector3d ER = (0.15 + 0.1 * std::abs(test::randomVector(rng)[0])) * a;
    const Eigen::Vector3d d = (a + 0.3 * test::randomVector(rng)).normalized();
    const Twist tau = ApproachTask::entryAlignmentTwist(a, d, ER, 0.7);
    // the tool point at R does not move: the twist is a pure rotation about R
    const Eigen::Vector3d v_R = tau.head<3>() + tau.tail<3>().cross(ER);
    EXPECT_LT(v_R.norm(), 1e-15);
    // the axis turns towards d: da/dt = w x a has a positive component along d's lateral part
    const Eigen::Vector3d da = tau.tail<3>().cross(a);
    const Eigen::Vector3d d_lat = d - d.dot(a) * a;
    EXPECT_NEAR(da.dot(d_lat), 0.7 * d_lat.squaredNorm(), 1e-12);
    // it lies in the alignment task's null space: L tau = 0
    const Eigen::Matrix<double, 3, 6> L = AlignmentTask::interactionMatrix(ER, a);
    EXPECT_LT((L * tau).norm(), 1e-12 * (1.0 + tau.norm()));
  }
}

// runs the approach of a kinematic (joint-mode, 1 ms) loop to its end and returns the angle
// (rad) between the tool axis and `entry` when the insertion begins
double approachEndAngle(const ControllerConfig& cfg, const Eigen::Vector3d& entry, Phase& phase) {
  const ArmModel arm = test::loadArm();
  const Eigen::Vector3d p_WR = test::defaultIncision();
  ControlStack stack(arm, test::defaultTool(), Path({p_WR, p_WR + 0.02 * entry}), p_WR, cfg);
  KinematicPlant plant(arm, PlantMode::Joint);
  plant.reset(test::defaultQ());
  ControlStepResult res;
  double angle = 1.0;
  for (int k = 0; k < 20000 && res.phase == Phase::Approach; ++k) {
    stack.step(plant.q(), res);
    KinematicsData kin;
    forwardKinematics(arm, plant.q(), kin);
    angle = std::acos(std::clamp(toolAxisWorld(kin, test::defaultTool()).dot(entry), -1.0, 1.0));
    plant.step(res.qd_cmd, res.twist_E, 0.001);
  }
  phase = res.phase;
  return angle;
}

TEST(ApproachTask, ClosedLoopApproachEndsAlongThePathEntry) {
  // a path entering 20 deg away from the tool's natural approach direction
  const Eigen::Vector3d entry = Eigen::Vector3d(std::sin(0.35), 0.0, -std::cos(0.35));
  ControllerConfig cfg;
  cfg.lambda = 5.0;
  cfg.approach_gain = 1.0;
  cfg.entry_alignment_gain = 1.0;
  Phase phase = Phase::Approach;
  const double aligned = approachEndAngle(cfg, entry, phase);
  ASSERT_EQ(phase, Phase::Insertion);
  EXPECT_LT(aligned, 2e-3) << "tool axis vs path entry at the end of the approach (rad)";

  // without the entry alignment the same approach ends far from the entry direction
  cfg.entry_alignment_gain = 0.0;
  const double plain = approachEndAngle(cfg, entry, phase);
  ASSERT_EQ(phase, Phase::Insertion);
  EXPECT_GT(plain, 0.1);
}

}  // namespace
}  // namespace rcmsim::control
