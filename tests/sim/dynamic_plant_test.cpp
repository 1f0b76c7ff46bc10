#include "rcmsim/sim/dynamic_plant.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>
#include <limits>
#include <regex>
#include <string>

#include "mujoco_fixture.hpp"
#include "rcmsim/control/trocar_frame.hpp"
#include "rcmsim/sim/world_loader.hpp"

// the shipped Panda has 7 joints
[[maybe_unused]] static constexpr int kTestArmDof = 7;

namespace rcmsim::sim {
namespace {

using control::JointVector;

MjModelShared loadShared(const WorldConfig& cfg) {
  return MjModelShared(test::loadWorldWithPanda(test::worldTemplatePath(), cfg));
}

// a world whose incision point lies on the tool at the default q, 0.15 m from the flange (the
// tool is inserted 5 cm through the trocar), with the outward normal along -tool axis
WorldConfig toolThroughTrocarConfig() {
  // flange pose at the default q, from MuJoCo (independent of the code under test)
  MjModelPtr m = test::loadWorldWithPanda(test::worldTemplatePath(), WorldConfig{});
  MjDataPtr d = makeData(m.get());
  mj_resetDataKeyframe(m.get(), d.get(), 0);
  mj_kinematics(m.get(), d.get());
  const int f = mj_name2id(m.get(), mjOBJ_SITE, "flange");
  const Eigen::Vector3d p_WF(d->site_xpos + 3 * f);
  const Eigen::Vector3d z_WF(d->site_xmat[9 * f + 2], d->site_xmat[9 * f + 5],
                             d->site_xmat[9 * f + 8]);
  WorldConfig cfg;
  cfg.incision_W = p_WF + 0.15 * z_WF;
  cfg.tissue_normal_W = -z_WF;
  return cfg;
}

class DynamicPlantTest : public test::MujocoTest {};

TEST_F(DynamicPlantTest, RejectsControlPeriodThatIsNotAMultipleOfTheTimestep) {
  MjModelShared m = loadShared(WorldConfig{});
  EXPECT_THROW(DynamicPlant(m, 0.0015), std::invalid_argument);
  EXPECT_THROW(DynamicPlant(m, 0.0), std::invalid_argument);
  EXPECT_THROW(DynamicPlant(m, 0.0004), std::invalid_argument);
  DynamicPlant p(m, 0.004);
  EXPECT_EQ(p.substeps(), 4);
}

TEST_F(DynamicPlantTest, ResetPutsArmAtInitialAnglesAndTrocarAtRest) {
  WorldConfig cfg;
  cfg.q_initial = test::pandaInitialQ();
  cfg.q_initial[0] = 0.3;
  DynamicPlant p(loadShared(cfg), 0.001);
  EXPECT_DOUBLE_EQ(p.q()[0], 0.3);
  EXPECT_DOUBLE_EQ(p.q()[3], -2.2);
  EXPECT_EQ(p.qd(), JointVector::Zero(kTestArmDof));
  EXPECT_EQ(p.trocarDisplacement(), 0.0);
  EXPECT_LT((p.p_WTrocar() - cfg.incision_W).norm(), 1e-12);
  EXPECT_LT((p.p_WIncision() - cfg.incision_W).norm(), 1e-12);
  EXPECT_LT((p.p_WT() - (p.X_WF() * Eigen::Vector3d(0, 0, 0.2))).norm(), 1e-12);
  EXPECT_LT((p.toolAxisWorld() - p.X_WF().linear().col(2)).norm(), 1e-15);
}

TEST_F(DynamicPlantTest, ArmHoldsItsPoseWithZeroCommandUnderGravity) {
  MjModelShared m = loadShared(WorldConfig{});
  DynamicPlant p(m, 0.001);
  const Eigen::Vector3d p0 = p.X_WF().translation();
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(p.step(JointVector::Zero(kTestArmDof)), StepStatus::kOk) << k;
  const double drift = (p.X_WF().translation() - p0).norm();
  std::printf("  flange drift over 1 s with gravity compensation: %.3g m\n", drift);
  EXPECT_LT(drift, 1e-9);  // measured 0: the compensation is exact for a resting arm
  EXPECT_NEAR(p.time(), 1.0, 1e-9);

  // the same world stepped without compensation sags: the check above can fail
  MjDataPtr d = makeData(m.get());
  mj_resetDataKeyframe(m.get(), d.get(), 0);
  mj_forward(m.get(), d.get());
  const int f = mj_name2id(m.get(), mjOBJ_SITE, "flange");
  const Eigen::Vector3d q0(d->site_xpos + 3 * f);
  for (int k = 0; k < 1000; ++k) mj_step(m.get(), d.get());
  const double sag = (Eigen::Vector3d(d->site_xpos + 3 * f) - q0).norm();
  std::printf("  flange drift over 1 s without compensation: %.3g m\n", sag);
  EXPECT_GT(sag, 1e-3);
}

TEST_F(DynamicPlantTest, TracksAJointVelocityCommand) {
  DynamicPlant p(loadShared(WorldConfig{}), 0.002);
  for (int joint : {0, 3, 5}) {
    p.reset();
    JointVector cmd = JointVector::Zero(kTestArmDof);
    cmd[joint] = 0.4;  // rad/s
    double worst = 0.0, worst_other = 0.0;
    for (int k = 0; k < 250; ++k) {  // 0.5 s
      ASSERT_EQ(p.step(cmd), StepStatus::kOk);
      if (p.time() >= 0.1 - 1e-12) {  // after a 0.1 s transient
        worst = std::max(worst, std::abs(p.qd()[joint] - cmd[joint]));
        JointVector others = p.qd();
        others[joint] = 0.0;
        worst_other = std::max(worst_other, others.cwiseAbs().maxCoeff());
      }
    }
    std::printf("  joint%d: max |qd - 0.4| after 0.1 s = %.3g rad/s, other joints %.3g rad/s\n",
                joint + 1, worst, worst_other);
    EXPECT_LT(worst, 0.05 * 0.4) << "joint" << joint + 1;
    EXPECT_LT(worst_other, 0.05 * 0.4) << "joint" << joint + 1;
  }
}

// docs/robots.md: each velocity servo follows its command as a first-order lag of time constant
// 1/omega (omega = 2000 rad/s by default: 0.5 ms); the arm's inertia couples the joints, so a
// step of one joint's command (the others held at 0) follows x(t) = (I - exp(-M^-1 K t)) u,
// K = diag(kv). The simulated response is checked against that linear model, computed here from
// MuJoCo's qM and the actuators' kv, and against the documented figures. The step is small
// enough (0.01 rad/s) that no servo reaches its effort limit (kv u < effort); a larger one is
// torque-limited and slower, as on a real arm.
TEST_F(DynamicPlantTest, AServoFollowsAStepAsTheCoupledFirstOrderLagOfItsBandwidth) {
  WorldConfig cfg;
  cfg.timestep = 1e-5;
  const MjModelShared m = loadShared(cfg);
  const double dt = 1e-5, u = 0.01;  // s, rad/s
  // the linear model at the start configuration: S = K^1/2 M^-1 K^1/2 is symmetric, and
  // exp(-M^-1 K t) = K^-1/2 V exp(-L t) V^T K^1/2
  DynamicPlant probe(m, dt);
  probe.reset();
  mj_forward(m.get(), probe.data());
  std::vector<mjtNum> M(m->nv * m->nv);
  mj_fullM(m.get(), M.data(), probe.data()->qM);
  const int n = kTestArmDof;
  Eigen::MatrixXd Ma(n, n);
  Eigen::VectorXd k(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) Ma(i, j) = M[probe.layout().arm_dof[i] * m->nv + probe.layout().arm_dof[j]];
    k[i] = m->actuator_gainprm[mjNGAIN * probe.layout().arm_act[i]] + m->dof_damping[probe.layout().arm_dof[i]];
  }
  const Eigen::VectorXd ks = k.cwiseSqrt();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(ks.asDiagonal() * Ma.inverse() * ks.asDiagonal());
  const auto linear = [&](int j, double t) {
    const Eigen::VectorXd e = (-eig.eigenvalues() * t).array().exp();
    const Eigen::MatrixXd E = ks.cwiseInverse().asDiagonal() * eig.eigenvectors() * e.asDiagonal() *
                              eig.eigenvectors().transpose() * ks.asDiagonal();
    return 1.0 - E(j, j);
  };
  for (int joint = 0; joint < n; ++joint) {
    DynamicPlant with(m, dt), without(m, dt);  // without: the reference (no step) to subtract
    with.reset();
    without.reset();
    JointVector cmd = JointVector::Zero(n);
    cmd[joint] = u;
    double t63 = -1.0, r1ms = 0.0, worst = 0.0;
    for (int s = 1; s <= 300; ++s) {  // 3 ms
      ASSERT_EQ(with.step(cmd), StepStatus::kOk);
      ASSERT_EQ(without.step(JointVector::Zero(n)), StepStatus::kOk);
      const double r = (with.qd()[joint] - without.qd()[joint]) / u;
      if (t63 < 0.0 && r >= 1.0 - std::exp(-1.0)) t63 = s * dt;
      if (s == 100) r1ms = r;
      worst = std::max(worst, std::abs(r - linear(joint, s * dt)));
    }
    std::printf("  joint%d: 63 %% of the step after %.2f ms, %.1f %% after 1 ms; largest difference "
                "from the linear model %.3g of the step\n",
                joint + 1, t63 * 1e3, 100.0 * r1ms, worst);
    EXPECT_LT(worst, 0.02) << "joint" << joint + 1;  // implicit Euler at 10 us against the exact lag
    EXPECT_GT(t63, 0.25e-3) << "joint" << joint + 1;
    EXPECT_LE(t63, 0.55e-3) << "joint" << joint + 1;  // 1/omega, with the tool's 3 %
    EXPECT_GT(r1ms, 0.8) << "joint" << joint + 1;
  }
}

// servoLag() is what the servos lag by: commanded qd_d + S qdd_d, the arm follows a ramp of
// joint velocities qd_d = a t to within what the period's discretisation leaves; commanded
// qd_d it lags by S a, and a lead with the diagonal of S only (an uncoupled model) leaves more
TEST_F(DynamicPlantTest, TheServoLagMatrixLetsTheServosFollowARampWithoutLag) {
  const MjModelShared m = loadShared(WorldConfig{});
  const int n = kTestArmDof;
  JointVector a(n);
  a << 0.3, -0.2, 0.25, 0.4, -0.3, 0.35, 0.5;  // rad/s^2
  control::JointMatrix S;
  {
    DynamicPlant probe(m, 0.001);
    probe.reset();
    probe.servoLag(S);
  }
  ASSERT_EQ(S.rows(), n);
  // S = Kv^-1 M: positive diagonal, and Kv S symmetric (M is)
  JointVector kv(n);
  {
    DynamicPlant probe(m, 0.001);
    for (int i = 0; i < n; ++i) kv[i] = m->actuator_gainprm[mjNGAIN * probe.layout().arm_act[i]];
  }
  const control::JointMatrix KS = kv.asDiagonal() * S;
  EXPECT_LT((KS - KS.transpose()).norm(), 1e-12 * KS.norm());
  for (int i = 0; i < n; ++i) EXPECT_GT(S(i, i), 0.0);
  const auto follow = [&](int mode) {  // 0: no lead, 1: S, 2: diag(S)
    DynamicPlant p(m, 0.001);
    p.reset();
    control::JointMatrix lead = S;
    if (mode == 2) lead = control::JointMatrix(S.diagonal().asDiagonal());
    double worst = 0.0;
    for (int k = 0; k < 200; ++k) {
      control::JointMatrix Sk;
      p.servoLag(Sk);  // at the current state, as the controller would read it
      if (mode == 2) Sk = control::JointMatrix(Sk.diagonal().asDiagonal());
      // the command held over (k, k+1]: the velocity the ramp has at its end, led by S a
      JointVector u = a * ((k + 1) * 0.001);
      if (mode != 0) u += Sk * a;
      EXPECT_EQ(p.step(u), StepStatus::kOk);
      if (k >= 150) worst = std::max(worst, (p.qd() - a * ((k + 1) * 0.001)).norm());
    }
    return worst;
  };
  const double none = follow(0), full = follow(1), diag = follow(2);
  std::printf("  ramp following error: no lead %.3g, lead S %.3g, lead diag(S) %.3g rad/s\n", none,
              full, diag);
  EXPECT_LT(full, 0.15 * none);
  EXPECT_LT(full, 0.5 * diag);
}

TEST_F(DynamicPlantTest, CommandIsClampedToTheVelocityLimit) {
  DynamicPlant p(loadShared(WorldConfig{}), 0.001);
  JointVector cmd = JointVector::Zero(kTestArmDof);
  cmd[6] = 10.0;
  p.step(cmd);
  EXPECT_DOUBLE_EQ(p.data()->ctrl[p.layout().arm_act[6]], 2.61);
  cmd[6] = std::nan("");
  EXPECT_EQ(p.step(cmd), StepStatus::kNonFinite);
}

// the breathing mount: the anchor moves on its sinusoid, the trocar follows it through its springs
// (below resonance: within the quasi-static lag m w^2 |a| / k), and the tissue plate moves with it
TEST_F(DynamicPlantTest, TheTrocarFollowsItsMovingAnchorThroughItsSprings) {
  const WorldConfig cfg;  // the tool is far above the trocar: no contact
  DynamicPlant p(loadShared(cfg), 0.001);
  TrocarMotion motion;
  motion.amplitude_R = Eigen::Vector3d(0.001, -0.002, 0.004);
  motion.frequency_hz = 0.5;
  motion.phase_rad = 0.3;
  p.setTrocarMotion(motion);
  const Eigen::Matrix3d R_WR = control::trocarFrameWorld(cfg.incision_W, cfg.tissue_normal_W).linear();
  const double w = 2.0 * M_PI * motion.frequency_hz;
  const double lag_bound = 2.0 * cfg.trocar_mass * w * w * motion.amplitude_R.norm() / cfg.trocar_stiffness;
  double worst = 0.0, farthest = 0.0;
  for (int k = 1; k <= 3000; ++k) {
    ASSERT_EQ(p.step(JointVector::Zero(kTestArmDof)), StepStatus::kOk);
    const double t = p.time();
    const Eigen::Vector3d a_W = R_WR * (motion.amplitude_R * std::sin(w * t + motion.phase_rad));
    EXPECT_LT((p.p_WIncisionNow() - (cfg.incision_W + a_W)).norm(), 1e-15) << t;
    farthest = std::max(farthest, a_W.norm());
    if (t >= 0.5) {  // after the start's transient (the anchor starts moving at full speed)
      worst = std::max(worst, (p.trocarCentreWorld() - (cfg.incision_W + a_W)).norm());
      EXPECT_NEAR(p.trocarDisplacement(), (p.trocarCentreWorld() - (cfg.incision_W + a_W)).norm(), 1e-12);
    }
  }
  std::printf("  anchor travel %.3g m; trocar off its anchor at most %.3g m (bound %.3g m)\n",
              farthest, worst, lag_bound);
  EXPECT_GT(farthest, 0.9 * motion.amplitude_R.norm());
  EXPECT_LT(worst, lag_bound);
  // the site "trocar" (MuJoCo's pose) and the analytic centre agree; the plate moved along
  EXPECT_LT((p.p_WTrocar() - p.trocarCentreWorld()).norm(), 1e-12);
  EXPECT_GT((p.p_WIncision() - cfg.incision_W).norm(), 0.1 * motion.amplitude_R.norm());
}

// a state MuJoCo cannot integrate is caught: the detector sees the NaN, and the step reports
// MuJoCo's bad-number warning (MuJoCo resets the data when it raises it)
TEST_F(DynamicPlantTest, ANonFiniteStateIsDetectedAndTheStepReportsMuJoCosWarning) {
  DynamicPlant p(loadShared(WorldConfig{}), 0.002);
  EXPECT_TRUE(p.stateFinite());
  p.data()->qvel[p.layout().arm_dof[2]] = std::nan("");
  EXPECT_FALSE(p.stateFinite());
  void (*fixture_handler)(const char*) = mju_user_warning;  // this warning is the expected one
  static int raised = 0;
  mju_user_warning = [](const char*) { ++raised; };
  const StepStatus st = p.step(JointVector::Zero(kTestArmDof));
  mju_user_warning = fixture_handler;
  EXPECT_EQ(raised, 1);
  EXPECT_EQ(st, StepStatus::kWarning);
  EXPECT_EQ(p.firstWarning().rfind("mjWARN_BADQVEL: bad number in qvel (raised 1 times", 0), 0u)
      << p.firstWarning();
  p.reset();
  EXPECT_EQ(p.firstWarning(), "");
  p.data()->qpos[p.layout().arm_qpos[0]] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(p.stateFinite());
}

// steady lateral / normal force on the trocar body: displacement x = F / k within 5 %
TEST_F(DynamicPlantTest, TrocarMountObeysHookesLaw) {
  for (double k : {200.0, 1500.0}) {
    WorldConfig cfg;
    const double tilt = 30.0 * M_PI / 180.0;
    cfg.tissue_normal_W = Eigen::Vector3d(std::sin(tilt), 0.0, std::cos(tilt));
    cfg.trocar_stiffness = k;
    cfg.trocar_damping = 10.0;
    cfg.trocar_normal_stiffness = 2.0 * k;
    DynamicPlant p(loadShared(cfg), 0.001);
    const Eigen::Isometry3d X_WR = control::trocarFrameWorld(cfg.incision_W, cfg.tissue_normal_W);
    for (int axis : {0, 1, 2}) {
      p.reset();
      const double F = 1.5;  // N
      const Eigen::Vector3d F_W = F * X_WR.linear().col(axis);
      for (int i = 0; i < 3; ++i) p.data()->xfrc_applied[6 * p.layout().trocar_body + i] = F_W[i];
      for (int s = 0; s < 1500; ++s) ASSERT_EQ(p.step(JointVector::Zero(kTestArmDof)), StepStatus::kOk);
      const double k_axis = axis == 2 ? 2.0 * k : k;
      const Eigen::Vector3d x_W = p.trocarDisplacementWorld();
      const double x_along = x_W.dot(X_WR.linear().col(axis));
      std::printf("  k %.0f N/m axis %d: x %.6g m, F/k %.6g m\n", k_axis, axis, x_along,
                  F / k_axis);
      EXPECT_NEAR(x_along, F / k_axis, 1e-4 * F / k_axis);  // settled: equal to 6 digits
      EXPECT_LT((x_W - x_along * X_WR.linear().col(axis)).norm(), 0.01 * F / k_axis);
      // displacement readout agrees with the moving site
      EXPECT_LT((p.p_WTrocar() - p.p_WIncision() - x_W).norm(), 1e-12);
      EXPECT_EQ(p.trocarContactCount(), 0);
    }
  }
}

// setBodyWrench is the push of a viewer's mouse: on the trocar body it is Hooke's law again,
// read through trocarJoints() (the replay's columns); zero releases it, reset() removes it
TEST_F(DynamicPlantTest, ABodyWrenchPushesTheTrocarByHookesLawAndIsRemovedByReset) {
  WorldConfig cfg;
  cfg.trocar_stiffness = 500.0;
  cfg.trocar_damping = 10.0;
  DynamicPlant p(loadShared(cfg), 0.001);
  const Eigen::Isometry3d X_WR = control::trocarFrameWorld(cfg.incision_W, cfg.tissue_normal_W);
  const double F = 2.0;  // N, along the trocar frame's y
  Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
  w.head<3>() = F * X_WR.linear().col(1);
  p.setBodyWrench(p.layout().trocar_body, w);
  for (int s = 0; s < 1500; ++s) ASSERT_EQ(p.step(JointVector::Zero(kTestArmDof)), StepStatus::kOk);
  const std::array<double, 5> q = p.trocarJoints();
  EXPECT_NEAR(q[1], F / cfg.trocar_stiffness, 1e-4 * F / cfg.trocar_stiffness);
  EXPECT_LT(std::abs(q[0]), 0.01 * F / cfg.trocar_stiffness);
  EXPECT_NEAR(q[1], p.trocarDisplacement(), 0.01 * F / cfg.trocar_stiffness);
  // released: the spring brings it back
  p.setBodyWrench(p.layout().trocar_body, Eigen::Matrix<double, 6, 1>::Zero());
  for (int s = 0; s < 1500; ++s) ASSERT_EQ(p.step(JointVector::Zero(kTestArmDof)), StepStatus::kOk);
  EXPECT_LT(std::abs(p.trocarJoints()[1]), 1e-3 * F / cfg.trocar_stiffness);
  // a push, then reset: gone
  p.setBodyWrench(p.layout().trocar_body, w);
  p.reset();
  for (int i = 0; i < 6 * p.model()->nbody; ++i) EXPECT_EQ(p.data()->xfrc_applied[i], 0.0);
  EXPECT_THROW(p.setBodyWrench(0, w), std::invalid_argument);
  EXPECT_THROW(p.setBodyWrench(p.model()->nbody, w), std::invalid_argument);
  w[3] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(p.setBodyWrench(1, w), std::invalid_argument);
}

// the tool inserted through the trocar and moved sideways pushes the ring; the measured contact
// force balances the spring and damper forces of the mount
TEST_F(DynamicPlantTest, ToolPushesTheRingAndContactForceBalancesTheMount) {
  WorldConfig cfg = toolThroughTrocarConfig();
  cfg.trocar_friction = 0.0;
  DynamicPlant p(loadShared(cfg), 0.001);
  EXPECT_LT((p.p_WIncision() - (p.X_WF() * Eigen::Vector3d(0, 0, 0.15))).norm(), 1e-9);
  EXPECT_EQ(p.trocarContactCount(), 0);  // centred: inside the clearance

  JointVector cmd = JointVector::Zero(kTestArmDof);
  cmd[0] = 0.02;  // rad/s: the tool at the trocar moves sideways at about 1 cm/s
  const Eigen::Isometry3d X_WR = control::trocarFrameWorld(cfg.incision_W, cfg.tissue_normal_W);
  const Eigen::Matrix3d R_RW = X_WR.linear().transpose();
  double worst_rel = 0.0;
  int checked = 0;
  for (int s = 0; s < 400; ++s) {
    ASSERT_EQ(p.step(cmd), StepStatus::kOk) << p.firstWarning();
    if (s >= 200) {
      // mount force from the trocar state: K x + C xdot (R frame)
      const mjData* d = p.data();
      Eigen::Vector3d f_mount_R;
      for (int i = 0; i < 3; ++i) {
        const double k_i = i == 2 ? cfg.normalStiffness() : cfg.trocar_stiffness;
        const double c_i = i == 2 ? cfg.normalDamping() : cfg.trocar_damping;
        f_mount_R[i] =
            k_i * d->qpos[p.layout().trocar_qpos[i]] + c_i * d->qvel[p.layout().trocar_dof[i]];
      }
      const Eigen::Vector3d f_contact_R = R_RW * p.trocarContactForceWorld();
      worst_rel = std::max(worst_rel, (f_contact_R - f_mount_R).norm() / f_mount_R.norm());
      ++checked;
    }
  }
  const double x = p.trocarDisplacement();
  std::printf(
      "  trocar displacement %.4g m, contact force %.4g N, contacts %d, max relative"
      " imbalance %.3g over %d periods\n",
      x, p.trocarContactForce(), p.trocarContactCount(), worst_rel, checked);
  EXPECT_GT(x, 1e-3);  // the ring is pushed well beyond the 0.5 mm clearance
  EXPECT_GT(p.trocarContactCount(), 0);
  EXPECT_LT(worst_rel, 0.05);
  // the ring is pushed in the direction the tool moves (+y for a positive joint1 rate at x > 0)
  EXPECT_GT(p.trocarDisplacementWorld().y(), 0.9 * x);
  EXPECT_GT(p.trocarContactForceWorld().y(), 0.0);
}

// the world's explicit tool/ring contact pairs (collision="predefined") produce the contacts
// MuJoCo's own dynamic detection produces from the geoms' contype/conaffinity and mixed
// parameters: the same run on both models gives the same ring push and contact force
TEST_F(DynamicPlantTest, PredefinedRingPairsMatchDynamicCollisionDetection) {
  WorldConfig cfg = toolThroughTrocarConfig();
  const std::string xml = test::generateWorldXmlWithPanda(readTextFile(test::worldTemplatePath()),
                                           "world.xml.in", cfg);
  ASSERT_NE(xml.find("collision=\"predefined\""), std::string::npos);
  std::string dynamic_xml = std::regex_replace(xml, std::regex(R"(<pair [^>]*/>)"), "");
  dynamic_xml = std::regex_replace(dynamic_xml, std::regex("collision=\"predefined\""),
                                   "collision=\"all\"");
  ASSERT_EQ(dynamic_xml.find("<pair"), std::string::npos);
  DynamicPlant pairs(MjModelShared(loadModelFromString(xml, "pairs.xml")), 0.001);
  DynamicPlant dynamic(MjModelShared(loadModelFromString(dynamic_xml, "dynamic.xml")), 0.001);
  ASSERT_EQ(pairs.model()->npair, cfg.trocar_ring_segments);
  ASSERT_EQ(pairs.model()->opt.collision, mjCOL_PAIR);
  ASSERT_EQ(dynamic.model()->npair, 0);
  ASSERT_EQ(dynamic.model()->opt.collision, mjCOL_ALL);
  JointVector cmd = JointVector::Zero(kTestArmDof);
  cmd[0] = 0.02;  // rad/s: the shaft pushes the ring sideways (see the test above)
  double worst_force = 0.0, worst_disp = 0.0;
  int max_contacts = 0;
  for (int s = 0; s < 400; ++s) {
    ASSERT_EQ(pairs.step(cmd), StepStatus::kOk);
    ASSERT_EQ(dynamic.step(cmd), StepStatus::kOk);
    ASSERT_EQ(pairs.trocarContactCount(), dynamic.trocarContactCount()) << "step " << s;
    max_contacts = std::max(max_contacts, pairs.trocarContactCount());
    worst_force = std::max(
        worst_force, (pairs.trocarContactForceWorld() - dynamic.trocarContactForceWorld()).norm());
    worst_disp = std::max(
        worst_disp, (pairs.trocarDisplacementWorld() - dynamic.trocarDisplacementWorld()).norm());
  }
  std::printf("  up to %d contacts; max force difference %.3g N (force %.3g N), displacement"
              " difference %.3g m\n", max_contacts, worst_force, pairs.trocarContactForce(),
              worst_disp);
  EXPECT_GT(max_contacts, 0);
  EXPECT_GT(pairs.trocarContactForce(), 0.1);
  EXPECT_LT(worst_force, 1e-12);  // bit-identical in this run (0 N printed)
  EXPECT_LT(worst_disp, 1e-15);
}

TEST_F(DynamicPlantTest, RejectsContactSubstepsOutsideOneToSixtyFour) {
  MjModelShared m = loadShared(WorldConfig{});
  EXPECT_THROW(DynamicPlant(m, 0.001, Integrator::kImplicitFast, 0), std::invalid_argument);
  EXPECT_THROW(DynamicPlant(m, 0.001, Integrator::kImplicitFast, 65), std::invalid_argument);
  EXPECT_EQ(DynamicPlant(m, 0.001).contactSubsteps(), DynamicPlant::kDefaultContactSubsteps);
  EXPECT_EQ(DynamicPlant(m, 0.001, Integrator::kImplicitFast, 64).contactSubsteps(), 64);
}

// away from the ring the split never happens: the run is the same to the bit
TEST_F(DynamicPlantTest, StepsAwayFromTheRingDoNotDependOnContactSubsteps) {
  MjModelShared m = loadShared(WorldConfig{});
  DynamicPlant one(m, 0.001, Integrator::kImplicitFast, 1), four(m, 0.001, Integrator::kImplicitFast, 4);
  JointVector cmd = JointVector::Zero(kTestArmDof);
  cmd[1] = 0.1;
  cmd[5] = -0.2;
  for (int k = 0; k < 300; ++k) {
    ASSERT_EQ(one.step(cmd), StepStatus::kOk);
    ASSERT_EQ(four.step(cmd), StepStatus::kOk);
    ASSERT_EQ(one.trocarContactCount(), 0);
  }
  EXPECT_EQ(one.q(), four.q());
  EXPECT_EQ(one.qd(), four.qd());
  EXPECT_EQ(one.time(), four.time());
}

// copies the integrated state of `from` into `to` (same world, another timestep)
void copyState(const DynamicPlant& from, DynamicPlant& to) {
  const mjModel* m = from.model();
  const mjData* a = from.data();
  mjData* b = to.data();
  mju_copy(b->qpos, a->qpos, m->nq);
  mju_copy(b->qvel, a->qvel, m->nv);
  mju_copy(b->qacc_warmstart, a->qacc_warmstart, m->nv);
  mju_copy(b->mocap_pos, a->mocap_pos, 3 * m->nmocap);
  mju_copy(b->mocap_quat, a->mocap_quat, 4 * m->nmocap);
  b->time = a->time;
}

// a physics step that starts at the ring is exactly contact_substeps steps of h / contact_substeps:
// the same state as a world whose timestep is that short, and the same mean ring force; the
// clock still advances by h
TEST_F(DynamicPlantTest, AStepAtTheRingIsSplitIntoShorterStepsOfTheSameWorld) {
  WorldConfig cfg = toolThroughTrocarConfig();
  DynamicPlant split(loadShared(cfg), 0.001, Integrator::kImplicitFast, 4);
  WorldConfig fine_cfg = cfg;
  fine_cfg.timestep = 0.001 / 4;
  DynamicPlant fine(loadShared(fine_cfg), 0.001, Integrator::kImplicitFast, 1);
  ASSERT_EQ(fine.substeps(), 4);
  JointVector cmd = JointVector::Zero(kTestArmDof);
  cmd[0] = 0.02;  // rad/s: the shaft pushes the ring sideways
  int k = 0;
  while (split.trocarContactCount() == 0 && k < 400) {
    ASSERT_EQ(split.step(cmd), StepStatus::kOk);
    ++k;
  }
  ASSERT_GT(split.trocarContactCount(), 0) << "the shaft never reached the ring";
  for (int n = 0; n < 50; ++n) {
    copyState(split, fine);
    ASSERT_EQ(split.step(cmd), StepStatus::kOk);
    ASSERT_EQ(fine.step(cmd), StepStatus::kOk);
    ASSERT_GT(split.trocarContactCount(), 0);
    EXPECT_EQ(split.q(), fine.q()) << "step " << n;
    EXPECT_EQ(split.qd(), fine.qd()) << "step " << n;
    EXPECT_EQ(split.trocarJoints(), fine.trocarJoints()) << "step " << n;
    EXPECT_LE((split.trocarContactForceWorld() - fine.trocarContactForceWorld()).norm(),
              1e-14 * fine.trocarContactForce()) << "step " << n;
    EXPECT_NEAR(split.time(), fine.time(), 1e-15);
  }
  EXPECT_NEAR(split.time(), (k + 50) * 0.001, 1e-12);  // the clock of whole steps
  // and the split does change the step: the same state stepped whole lands elsewhere
  DynamicPlant whole(loadShared(cfg), 0.001, Integrator::kImplicitFast, 1);
  copyState(split, whole);
  copyState(split, fine);
  ASSERT_EQ(whole.step(cmd), StepStatus::kOk);
  ASSERT_EQ(fine.step(cmd), StepStatus::kOk);
  EXPECT_NE(whole.trocarJoints(), fine.trocarJoints());
}

// the split starts a step before the contact does: a shaft within the pairs' gap (a contact
// MuJoCo reports without force) already gets the split step, so the first step that touches is
// resolved too
TEST_F(DynamicPlantTest, AStepThatStartsInTheGapBeforeTheRingIsSplitToo) {
  WorldConfig cfg = toolThroughTrocarConfig();
  ASSERT_GT(cfg.trocar_contact_lookahead, 0.0);
  DynamicPlant split(loadShared(cfg), 0.001, Integrator::kImplicitFast, 4);
  WorldConfig fine_cfg = cfg;
  fine_cfg.timestep = 0.001 / 4;
  DynamicPlant fine(loadShared(fine_cfg), 0.001, Integrator::kImplicitFast, 1);
  JointVector cmd = JointVector::Zero(kTestArmDof);
  cmd[0] = 0.02;  // rad/s: the shaft closes on the ring at about 1 cm/s
  int k = 0;
  // until the shaft is in the gap: a contact reported, none exerting force
  while (!(split.data()->ncon > 0 && split.trocarContactCount() == 0) && k < 400) {
    ASSERT_EQ(split.step(cmd), StepStatus::kOk);
    ++k;
  }
  ASSERT_LT(k, 400) << "the shaft never came within the gap of the ring";
  EXPECT_EQ(split.trocarContactForce(), 0.0);
  copyState(split, fine);
  ASSERT_EQ(split.step(cmd), StepStatus::kOk);
  ASSERT_EQ(fine.step(cmd), StepStatus::kOk);
  EXPECT_EQ(split.q(), fine.q());
  EXPECT_EQ(split.trocarJoints(), fine.trocarJoints());
}

// the ring force is the mean over the control period's physics steps, not the last one's
TEST_F(DynamicPlantTest, TheRingForceIsTheMeanOverTheControlPeriod) {
  MjModelShared m = loadShared(toolThroughTrocarConfig());
  DynamicPlant each(m, 0.001, Integrator::kImplicitFast, 1), pair(m, 0.002, Integrator::kImplicitFast, 1);
  JointVector cmd = JointVector::Zero(kTestArmDof);
  cmd[0] = 0.02;
  int checked = 0;
  for (int k = 0; k < 200; ++k) {
    ASSERT_EQ(each.step(cmd), StepStatus::kOk);
    const Eigen::Vector3d f_a = each.trocarContactForceWorld();
    ASSERT_EQ(each.step(cmd), StepStatus::kOk);
    const Eigen::Vector3d f_b = each.trocarContactForceWorld();
    ASSERT_EQ(pair.step(cmd), StepStatus::kOk);
    ASSERT_EQ(pair.q(), each.q());  // the same physics steps
    const Eigen::Vector3d mean = 0.5 * (f_a + f_b);
    EXPECT_LE((pair.trocarContactForceWorld() - mean).norm(), 1e-14 * (1.0 + mean.norm())) << k;
    if ((f_a - f_b).norm() > 1e-6) ++checked;  // periods where the last step alone would differ
  }
  EXPECT_GT(checked, 10);
}

TEST_F(DynamicPlantTest, PlantsShareOneModel) {
  MjModelShared m = loadShared(WorldConfig{});
  DynamicPlant a(m, 0.001), b(m, 0.001);
  JointVector cmd = JointVector::Zero(kTestArmDof);
  cmd[1] = 0.1;
  for (int s = 0; s < 50; ++s) a.step(cmd);
  EXPECT_EQ(b.q(), test::pandaInitialQ());
  EXPECT_GT(a.q()[1] - b.q()[1], 0.003);
  EXPECT_EQ(a.model(), b.model());
}

}  // namespace
}  // namespace rcmsim::sim
