#include "rcmsim/control/control_stack.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "closed_loop_support.hpp"
#include "rcmsim/control/kinematics.hpp"

namespace rcmsim::control {
namespace {

bool allFinite(const ControlStepResult& o) {
  return o.qd_cmd.allFinite() && o.twist_E.allFinite() && std::isfinite(o.e1_norm) &&
         std::isfinite(o.rcm_error_m) && std::isfinite(o.path_error_m) &&
         std::isfinite(o.path_progress) && o.p_WT.allFinite() && o.v_t_W.allFinite();
}

Path shortPath(const Eigen::Vector3d& p_WR) { return Path({p_WR, p_WR + Eigen::Vector3d(0, 0, -0.02)}); }

class ControlStackTest : public ::testing::Test {
 protected:
  ArmModel arm = test::loadArm();
  ToolModel tool = test::defaultTool();
  Eigen::Vector3d p_WR = test::defaultIncision();
  ControllerConfig cfg;
};

TEST_F(ControlStackTest, AlignmentErrorDecaysAtRateLambdaDuringTheApproach) {
  // a short period makes the Euler step close to the continuous law de1/dt = -lambda e1
  const double dt = 0.001;
  ControlStack stack(arm, tool, shortPath(p_WR), p_WR, cfg);
  KinematicPlant plant(arm, PlantMode::Joint);
  std::vector<test::StepRecord> log;
  ASSERT_TRUE(test::runLoop(stack, plant, test::defaultQ(), dt, 500, log));
  const double e0 = log.front().out.e1_norm;
  ASSERT_GT(e0, 0.1);  // about 10 degrees misaligned at the default q
  int checked = 0;
  for (std::size_t k = 10; k < log.size(); ++k) {
    const ControlStepResult& o = log[k].out;
    ASSERT_TRUE(allFinite(o)) << "step " << k;
    ASSERT_EQ(o.phase, Phase::Approach);
    ASSERT_EQ(o.status, ControlStatus::Ok);
    const double rate = -std::log(o.e1_norm / e0) / (static_cast<double>(k) * dt);
    EXPECT_NEAR(rate / cfg.lambda, 1.0, 0.01) << "step " << k;
    ++checked;
  }
  EXPECT_GT(checked, 400);
  // the tip approaches: |TR| decreases at every step once aligned
  for (std::size_t k = 100; k < log.size(); ++k) {
    EXPECT_LT(log[k].out.tip_to_incision_m, log[k - 1].out.tip_to_incision_m);
  }
}

TEST_F(ControlStackTest, DeadBeatAlignmentAtThePapersPeriod) {
  ControlStack stack(arm, tool, shortPath(p_WR), p_WR, cfg);
  KinematicPlant plant(arm, PlantMode::Pose);
  std::vector<test::StepRecord> log;
  ASSERT_TRUE(test::runLoop(stack, plant, test::defaultQ(), 0.1, 3, log));
  // lambda * dt = 1: the first-order part of e1 is cancelled in one step
  EXPECT_LT(log[1].out.e1_norm, 0.02 * log[0].out.e1_norm);
  EXPECT_LT(log[2].out.e1_norm, 0.02 * log[1].out.e1_norm);
}

TEST_F(ControlStackTest, AnalyticAndSvdVariantsGiveTheSameCommands) {
  ControllerConfig svd = cfg;
  svd.null_space = NullSpaceMethod::Svd;
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  ASSERT_TRUE(test::approachDryRun(arm, tool, p_WR, cfg, PlantMode::Pose, test::defaultQ(), 0.1, a_W));
  ControlStack s1(arm, tool, Path(test::replicationPathPoints(p_WR, a_W)), p_WR, cfg);
  ControlStack s2(arm, tool, Path(test::replicationPathPoints(p_WR, a_W)), p_WR, svd);
  KinematicPlant plant(arm, PlantMode::Pose);
  std::vector<test::StepRecord> log;
  ASSERT_TRUE(test::runLoop(s1, plant, test::defaultQ(), 0.1, 400, log));
  int insertion = 0;
  for (const test::StepRecord& r : log) {
    ControlStepResult o2;
    s2.step(r.q, o2);
    ASSERT_EQ(o2.phase, r.out.phase);
    EXPECT_LT((o2.qd_cmd - r.out.qd_cmd).norm(), 1e-10 * (1.0 + r.out.qd_cmd.norm()));
    if (r.out.phase == Phase::Insertion) ++insertion;
  }
  EXPECT_GT(insertion, 100);
}

TEST_F(ControlStackTest, AResetStackRunsTheSameLoopAsANewOne) {
  // a closed loop through approach, a sharp-cornered insertion and the end, in both limit modes:
  // run, reset, run again gives the same commands to the bit as the first run, and a new
  // stack's; the state after reset() is the constructor's
  for (LimitMode mode : {LimitMode::Enforce, LimitMode::Report}) {
    SCOPED_TRACE(mode == LimitMode::Enforce ? "enforce" : "report");
    ControllerConfig c = cfg;
    c.limit_mode = mode;
    c.period = 0.001;
    c.limits = test::pandaLimits();
    Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
    ASSERT_TRUE(test::approachDryRun(arm, tool, p_WR, c, PlantMode::Pose, test::defaultQ(), 0.001, a_W));
    const Eigen::Vector3d e1 = a_W.unitOrthogonal();
    const Path path({p_WR, p_WR + 0.004 * a_W, p_WR + 0.004 * a_W + 0.003 * e1,
                     p_WR + 0.007 * a_W + 0.003 * e1});
    ControlStack stack(arm, tool, path, p_WR, c);
    const ControlStack::State fresh = stack.state();
    std::vector<std::vector<test::StepRecord>> runs(3);
    for (int r = 0; r < 2; ++r) {
      KinematicPlant plant(arm, PlantMode::Pose);
      test::runLoop(stack, plant, test::defaultQ(), c.period, 40000, runs[r]);
      if (r == 0) {
        EXPECT_EQ(runs[0].back().out.phase, Phase::Done);
        EXPECT_NE(stack.state().phase, fresh.phase);
      }
      stack.reset();
      EXPECT_EQ(stack.state().phase, fresh.phase);
      EXPECT_EQ(stack.state().p_WR, fresh.p_WR);
      EXPECT_EQ(stack.state().start_handover, fresh.start_handover);
      EXPECT_EQ(stack.state().handover, fresh.handover);
      EXPECT_EQ(stack.state().path_out.progress, fresh.path_out.progress);
      EXPECT_EQ(stack.state().law_out.T_W, fresh.law_out.T_W);
    }
    ControlStack other(arm, tool, path, p_WR, c);
    KinematicPlant plant(arm, PlantMode::Pose);
    test::runLoop(other, plant, test::defaultQ(), c.period, 40000, runs[2]);
    for (int r = 1; r < 3; ++r) {
      ASSERT_EQ(runs[r].size(), runs[0].size());
      for (std::size_t k = 0; k < runs[0].size(); ++k) {
        ASSERT_EQ(runs[r][k].out.qd_cmd, runs[0][k].out.qd_cmd) << "run " << r << " step " << k;
      }
    }
  }
}

TEST_F(ControlStackTest, PhasesAndProgressAreMonotone) {
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  ASSERT_TRUE(test::approachDryRun(arm, tool, p_WR, cfg, PlantMode::Pose, test::defaultQ(), 0.1, a_W));
  ControlStack stack(arm, tool, Path(test::replicationPathPoints(p_WR, a_W)), p_WR, cfg);
  KinematicPlant plant(arm, PlantMode::Pose);
  std::vector<test::StepRecord> log;
  ASSERT_TRUE(test::runLoop(stack, plant, test::defaultQ(), 0.1, 2000, log));
  int phase = 0;
  double progress = 0.0;
  for (const test::StepRecord& r : log) {
    ASSERT_TRUE(allFinite(r.out));
    ASSERT_GE(static_cast<int>(r.out.phase), phase);
    ASSERT_GE(r.out.path_progress, progress);
    phase = static_cast<int>(r.out.phase);
    progress = r.out.path_progress;
    if (r.out.phase == Phase::Insertion && r.out.tip_to_incision_m > 2e-3) {
      EXPECT_EQ(r.out.status, ControlStatus::Ok);
    }
  }
  EXPECT_EQ(log.back().out.phase, Phase::Done);
  EXPECT_NEAR(log.back().out.path_progress, 1.0, 1e-9);
  EXPECT_EQ(log.back().out.v_t_W.norm(), 0.0);
}

TEST_F(ControlStackTest, SharpCornersAreFollowedToTheEndWithTheArm) {
  // entry along the tool axis, then three 90-degree corners, each leg sampled every 0.5 mm
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  ASSERT_TRUE(test::approachDryRun(arm, tool, p_WR, cfg, PlantMode::Pose, test::defaultQ(), 0.1, a_W));
  Eigen::Vector3d b1, b2;
  test::lateralFrame(a_W, b1, b2);
  const Eigen::Vector3d c[] = {p_WR, p_WR + 0.03 * a_W, p_WR + 0.03 * a_W + 0.006 * b1,
                               p_WR + 0.03 * a_W + 0.006 * b1 + 0.006 * b2,
                               p_WR + 0.024 * a_W + 0.006 * b1 + 0.006 * b2};
  std::vector<Eigen::Vector3d> pts{c[0]};
  for (int leg = 0; leg < 4; ++leg) {
    const int n = static_cast<int>(std::lround((c[leg + 1] - c[leg]).norm() / 5e-4));
    for (int i = 1; i <= n; ++i) pts.push_back(c[leg] + (c[leg + 1] - c[leg]) * (double(i) / n));
  }
  const Path path(pts);
  ControlStack stack(arm, tool, path, p_WR, cfg);
  KinematicPlant plant(arm, PlantMode::Pose);
  std::vector<test::StepRecord> log;
  ASSERT_TRUE(test::runLoop(stack, plant, test::defaultQ(), 0.1, 3000, log));
  ASSERT_EQ(log.back().out.phase, Phase::Done);
  int stalled = 0, max_stalled = 0, insertion = 0;
  double progress = 0.0, max_rcm = 0.0;
  for (const test::StepRecord& r : log) {
    ASSERT_TRUE(allFinite(r.out));
    if (r.out.phase != Phase::Insertion) continue;
    ++insertion;
    stalled = (r.out.path_progress > progress) ? 0 : stalled + 1;
    max_stalled = std::max(max_stalled, stalled);
    progress = r.out.path_progress;
    max_rcm = std::max(max_rcm, r.out.rcm_error_m);
  }
  std::printf("corners with the arm: %d insertion steps, longest pause %d steps, max RCM %.3f um\n",
              insertion, max_stalled, max_rcm * 1e6);
  EXPECT_LE(max_stalled, 2);
  EXPECT_LT(insertion, path.length() / (cfg.v_tissue * 0.1) + 20);
  EXPECT_LT(max_rcm, 1e-6);
}

// ---- command limits (Enforce): checked by finite differences of the commands, here

// the recorded commands' ratios to the limits, by finite differences (test::commandRatios)
test::CommandRatioMax commandRatios(const std::vector<test::StepRecord>& log,
                                    const CommandLimits& l, double dt) {
  std::vector<JointVector> qd;
  for (const test::StepRecord& s : log) qd.push_back(s.out.qd_cmd);
  return test::commandRatios(qd, l, dt);
}

// entry along the tool axis at the end of the approach, then three sharp 90-degree corners
Path sharpCornerPath(const ArmModel& arm, const ToolModel& tool, const Eigen::Vector3d& p_WR,
                     const ControllerConfig& cfg, double dt) {
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  EXPECT_TRUE(test::approachDryRun(arm, tool, p_WR, cfg, PlantMode::Joint, test::defaultQ(), dt, a_W));
  Eigen::Vector3d b1, b2;
  test::lateralFrame(a_W, b1, b2);
  return Path({p_WR, p_WR + 0.01 * a_W, p_WR + 0.01 * a_W + 0.004 * b1,
               p_WR + 0.01 * a_W + 0.004 * b1 + 0.004 * b2,
               p_WR + 0.016 * a_W + 0.004 * b1 + 0.004 * b2});
}

class EnforcedLimitsTest : public ControlStackTest {
 protected:
  void SetUp() override {
    cfg.period = 0.001;
    cfg.limits = test::pandaLimits();
    cfg.limit_mode = LimitMode::Enforce;
  }
};

TEST_F(EnforcedLimitsTest, SharpCornersAtOneKilohertzStayAdmissibleOnThePath) {
  const double dt = cfg.period;
  const Path path = sharpCornerPath(arm, tool, p_WR, cfg, dt);
  ControlStack stack(arm, tool, path, p_WR, cfg);
  KinematicPlant plant(arm, PlantMode::Joint);
  std::vector<test::StepRecord> log;
  ASSERT_TRUE(test::runLoop(stack, plant, test::defaultQ(), dt, 60000, log));
  ASSERT_EQ(log.back().out.phase, Phase::Done);
  const test::CommandRatioMax r = commandRatios(log, cfg.limits, dt);
  double max_rcm = 0.0, max_path = 0.0, t_insertion = 0.0;
  int limited = 0;
  for (const test::StepRecord& s : log) {
    ASSERT_TRUE(allFinite(s.out));
    limited += s.out.limited ? 1 : 0;
    if (s.out.phase != Phase::Insertion) continue;
    t_insertion += dt;
    max_rcm = std::max(max_rcm, s.out.rcm_error_m);
    if (s.out.path_progress > 0.01) max_path = std::max(max_path, s.path_error_global);
  }
  std::printf("enforced, sharp corners: ratios v %.3f a %.3f j %.3f, net %d steps, RCM max %.3g m, "
              "path max %.3g m, insertion %.2f s (nominal %.2f s)\n",
              r.v, r.a, r.j, limited, max_rcm, max_path, t_insertion, path.length() / cfg.v_tissue);
  EXPECT_LE(r.v, 1.0);
  EXPECT_LE(r.a, 1.0);
  EXPECT_LE(r.j, 1.0);
  // the joint plant integrates qd to first order, O(dt) per unit rotation: about a micron
  EXPECT_LT(max_rcm, 2e-6);
  // the tip turns at each vertex within the corner tolerance (plus the plant's own lag)
  EXPECT_LT(max_path, cfg.corner_tolerance + 2e-6);
  EXPECT_LT(t_insertion, 1.5 * path.length() / cfg.v_tissue);

  // negative control: the unlimited controller on the same path is far outside the limits
  ControllerConfig raw = cfg;
  raw.limit_mode = LimitMode::Report;
  ControlStack unlimited(arm, tool, path, p_WR, raw);
  ASSERT_TRUE(test::runLoop(unlimited, plant, test::defaultQ(), dt, 60000, log));
  const test::CommandRatioMax rr = commandRatios(log, cfg.limits, dt);
  EXPECT_GT(rr.j, 10.0);
  EXPECT_GT(rr.a, 10.0);
}

// docs/command-limits.md: during the approach the whole twist is capped at max_tip_speed (tip)
// and max_tool_angular_speed; from the default start both caps are reached, so a looser cap
// shows
TEST_F(EnforcedLimitsTest, TheApproachTwistIsCappedInTipAndAngularSpeed) {
  const double dt = cfg.period;
  ControlStack stack(arm, tool, shortPath(p_WR), p_WR, cfg);
  KinematicPlant plant(arm, PlantMode::Joint);
  std::vector<test::StepRecord> log;
  ASSERT_TRUE(test::runLoop(stack, plant, test::defaultQ(), dt, 4000, log));
  double v_max = 0.0, w_max = 0.0;
  int approach = 0;
  for (const test::StepRecord& s : log) {
    if (s.out.phase != Phase::Approach) break;
    const Eigen::Vector3d v = s.out.twist_E.head<3>(), w = s.out.twist_E.tail<3>();
    v_max = std::max(v_max, (v + w.cross(tool.p_FT())).norm());
    w_max = std::max(w_max, w.norm());
    ++approach;
  }
  std::printf("approach: %d steps, tip speed max %.6g m/s (cap %.3g), angular max %.6g rad/s (cap %.3g)\n",
              approach, v_max, cfg.max_tip_speed, w_max, cfg.max_tool_angular_speed);
  ASSERT_GT(approach, 100);
  EXPECT_LE(v_max, cfg.max_tip_speed * (1.0 + 1e-9));
  EXPECT_LE(w_max, cfg.max_tool_angular_speed * (1.0 + 1e-9));
  // the caps bind (else this test could not see them)
  EXPECT_GE(std::max(v_max / cfg.max_tip_speed, w_max / cfg.max_tool_angular_speed), 0.99);
}

// docs/command-limits.md: the path's speed scale rises from rest to full no faster than
// lambda / speed_ramp_time_constants (5 time constants of the alignment); a shorter ramp is
// faster, so the bound is the ramp's and not the joint limits'
TEST_F(EnforcedLimitsTest, ThePathSpeedRampsNoFasterThanLambdaOverTheRampConstants) {
  const double dt = cfg.period;
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  ASSERT_TRUE(test::approachDryRun(arm, tool, p_WR, cfg, PlantMode::Joint, test::defaultQ(), dt, a_W));
  const Path path(test::replicationPathPoints(p_WR, a_W));
  const auto rampRate = [&](const ControllerConfig& c) {
    ControlStack stack(arm, tool, path, p_WR, c);
    KinematicPlant plant(arm, PlantMode::Joint);
    std::vector<test::StepRecord> log;
    EXPECT_TRUE(test::runLoop(stack, plant, test::defaultQ(), dt, 60000, log));
    double rate = 0.0, sigma_max = 0.0;
    for (std::size_t k = 1; k < log.size(); ++k) {
      if (log[k].out.phase != Phase::Insertion || log[k - 1].out.phase != Phase::Insertion) continue;
      rate = std::max(rate, (log[k].out.speed_scale - log[k - 1].out.speed_scale) / dt);
      sigma_max = std::max(sigma_max, log[k].out.speed_scale);
    }
    EXPECT_GT(sigma_max, 0.99);  // it reaches full speed
    return rate;
  };
  const double rate = rampRate(cfg);
  ControllerConfig fast = cfg;
  fast.speed_ramp_time_constants = 0.5;
  const double fast_rate = rampRate(fast);
  const double bound = cfg.lambda / cfg.speed_ramp_time_constants;
  std::printf("speed scale: max rate %.6g 1/s (bound %.3g); with 0.5 time constants %.6g 1/s\n", rate, bound,
              fast_rate);
  EXPECT_LE(rate, bound * (1.0 + 1e-9));
  EXPECT_GE(rate, 0.9 * bound);
  EXPECT_GT(fast_rate, 1.5 * bound);
}

TEST_F(EnforcedLimitsTest, TheFirstCommandFromRestIsJerkLimited) {
  ControlStack stack(arm, tool, shortPath(p_WR), p_WR, cfg);
  ControlStepResult out;
  stack.step(test::defaultQ(), out);
  EXPECT_EQ(out.phase, Phase::Approach);
  EXPECT_FALSE(out.limited);  // the speed scaling, not the net, starts it from rest
  for (int i = 0; i < kTestArmDof; ++i) {
    EXPECT_LE(std::abs(out.qd_cmd[i]), cfg.limits.jerk[i] * cfg.period * cfg.period);
  }
  // the unlimited controller's first command is far beyond it
  ControllerConfig raw = cfg;
  raw.limit_mode = LimitMode::Report;
  ControlStack unlimited(arm, tool, shortPath(p_WR), p_WR, raw);
  unlimited.step(test::defaultQ(), out);
  EXPECT_GT(out.qd_cmd.cwiseAbs().maxCoeff(), 100.0 * cfg.limits.jerk[1] * cfg.period * cfg.period);
}

TEST_F(EnforcedLimitsTest, AHoldBrakesWithinTheLimits) {
  const double dt = cfg.period;
  const Path path = sharpCornerPath(arm, tool, p_WR, cfg, dt);
  ControlStack stack(arm, tool, path, p_WR, cfg);
  KinematicPlant plant(arm, PlantMode::Joint);
  std::vector<test::StepRecord> log;
  // in the approach at full speed, then the measurements turn non-finite: a hold
  plant.reset(test::defaultQ());
  for (int k = 0; k < 3000; ++k) {
    test::StepRecord r;
    stack.step(plant.q(), r.out);
    log.push_back(r);
    ASSERT_TRUE(plant.step(r.out.qd_cmd, r.out.twist_E, dt));
  }
  ASSERT_EQ(log.back().out.phase, Phase::Approach);
  // fast enough that stopping in one step would break the limits
  const double a_stop = (log.back().out.qd_cmd.array().abs() / (cfg.limits.acceleration.array() * dt)).maxCoeff();
  ASSERT_GT(a_stop, 2.0);
  const JointVector nan = JointVector::Constant(kTestArmDof, std::nan(""));
  int limited = 0;
  for (int k = 0; k < 500; ++k) {
    test::StepRecord r;
    stack.step(nan, r.out);
    EXPECT_EQ(r.out.status, ControlStatus::NonFiniteInput);
    limited += r.out.limited ? 1 : 0;
    log.push_back(r);
  }
  const test::CommandRatioMax rr = commandRatios(log, cfg.limits, dt);
  EXPECT_LE(rr.a, 1.0);
  EXPECT_LE(rr.j, 1.0);
  EXPECT_GT(limited, 1);  // the net did the braking, and says so
  EXPECT_EQ(log.back().out.qd_cmd, JointVector::Zero(kTestArmDof));
}

// ---- guards: each a documented status and finite, zero or reduced outputs

// docs/disturbances.md: a moving incision estimate adds its velocity to the whole tool, the
// flange twist's linear part R_EW v_WR, and nothing to the angular part
TEST_F(ControlStackTest, AMovingIncisionEstimateAddsItsVelocityToTheTwist) {
  cfg.limit_mode = LimitMode::Report;  // no speed scaling between the two
  const Eigen::Vector3d v_WR(1e-3, -2e-3, 5e-4);
  ControlStack still(arm, tool, shortPath(p_WR), p_WR, cfg);
  ControlStack moving(arm, tool, shortPath(p_WR), p_WR, cfg);
  still.setIncisionEstimate(p_WR, Eigen::Vector3d::Zero());
  moving.setIncisionEstimate(p_WR, v_WR);
  ControlStepResult a, b;
  still.step(test::defaultQ(), a);
  moving.step(test::defaultQ(), b);
  KinematicsData kin;
  forwardKinematics(arm, test::defaultQ(), kin);
  const Eigen::Vector3d expected = kin.X_WF.linear().transpose() * v_WR;
  const Twist d = b.twist_E - a.twist_E;
  EXPECT_LT((d.head<3>() - expected).norm(), 1e-15) << d.transpose();
  EXPECT_LT(d.tail<3>().norm(), 1e-15);
  EXPECT_GT(expected.norm(), 1e-3);
}

TEST_F(ControlStackTest, NonFiniteJointsHold) {
  ControlStack stack(arm, tool, shortPath(p_WR), p_WR, cfg);
  JointVector q = test::defaultQ();
  q[3] = std::numeric_limits<double>::quiet_NaN();
  ControlStepResult o;
  stack.step(q, o);
  EXPECT_EQ(o.status, ControlStatus::NonFiniteInput);
  EXPECT_EQ(o.qd_cmd.norm(), 0.0);
  EXPECT_TRUE(allFinite(o));
}

TEST_F(ControlStackTest, ToolPointingAwayHolds) {
  KinematicsData kin;
  forwardKinematics(arm, test::defaultQ(), kin);
  const Eigen::Vector3d a_W = toolAxisWorld(kin, tool);
  const Eigen::Vector3d behind = kin.X_WF.translation() - 0.1 * a_W;  // a = -u exactly
  ControlStack stack(arm, tool, shortPath(behind), behind, cfg);
  ControlStepResult o;
  stack.step(test::defaultQ(), o);
  EXPECT_EQ(o.status, ControlStatus::ToolPointsAway);
  EXPECT_LT(o.e1_norm, 1e-12);  // the unstable equilibrium e1 = 0
  EXPECT_EQ(o.qd_cmd.norm(), 0.0);
  EXPECT_TRUE(allFinite(o));
}

TEST_F(ControlStackTest, LargeMisalignmentHolds) {
  KinematicsData kin;
  forwardKinematics(arm, test::defaultQ(), kin);
  Eigen::Vector3d b1, b2;
  test::lateralFrame(toolAxisWorld(kin, tool), b1, b2);
  const Eigen::Vector3d aside = kin.X_WF.translation() + 0.1 * b1 + 0.01 * toolAxisWorld(kin, tool);
  ControlStack stack(arm, tool, shortPath(aside), aside, cfg);
  ControlStepResult o;
  stack.step(test::defaultQ(), o);
  EXPECT_EQ(o.status, ControlStatus::MisalignmentTooLarge);
  EXPECT_EQ(o.qd_cmd.norm(), 0.0);
  EXPECT_TRUE(allFinite(o));
}

TEST_F(ControlStackTest, FlangeAtIncisionHolds) {
  KinematicsData kin;
  forwardKinematics(arm, test::defaultQ(), kin);
  const Eigen::Vector3d at_flange = kin.X_WF.translation();
  ControlStack stack(arm, tool, shortPath(at_flange), at_flange, cfg);
  ControlStepResult o;
  stack.step(test::defaultQ(), o);
  EXPECT_EQ(o.status, ControlStatus::FlangeAtIncision);
  EXPECT_TRUE(allFinite(o));
}

TEST_F(ControlStackTest, IncisionBesideTheTipGivesAlignmentOnly) {
  // R beside the tip (a . TR = 0) while the approach is declared done
  KinematicsData kin;
  forwardKinematics(arm, test::defaultQ(), kin);
  Eigen::Vector3d b1, b2;
  test::lateralFrame(toolAxisWorld(kin, tool), b1, b2);
  const Eigen::Vector3d beside = toolTipWorld(kin, tool) + 0.05 * b1;
  ControllerConfig c = cfg;
  c.approach_tolerance = 0.1;
  ControlStack stack(arm, tool, shortPath(beside), beside, c);
  ControlStepResult o;
  stack.step(test::defaultQ(), o);
  EXPECT_EQ(o.phase, Phase::Insertion);
  EXPECT_EQ(o.status, ControlStatus::TipBesideAxis);
  EXPECT_TRUE(allFinite(o));
  EXPECT_LT((o.twist_E - stack.alignment().tau1).norm(), 1e-15);  // tau2 = 0
}

TEST_F(ControlStackTest, TipAtIncisionCommandsAxialMotionOnly) {
  // the tip exactly at R at the start of the insertion: |TR| = 0
  KinematicsData kin;
  forwardKinematics(arm, test::defaultQ(), kin);
  const Eigen::Vector3d tip = toolTipWorld(kin, tool);
  const Eigen::Vector3d a_W = toolAxisWorld(kin, tool);
  ControlStack stack(arm, tool, Path({tip, tip + 0.01 * a_W}), tip, cfg);
  ControlStepResult o;
  stack.step(test::defaultQ(), o);
  EXPECT_EQ(o.phase, Phase::Insertion);
  EXPECT_EQ(o.status, ControlStatus::TipAtIncision);
  EXPECT_TRUE(allFinite(o));
  EXPECT_NEAR(o.twist_E.head<3>().norm(), cfg.v_tissue, 1e-12);  // along the axis, at v_tissue
  EXPECT_NEAR(o.twist_E[2], cfg.v_tissue, 1e-12);
  EXPECT_LT(o.twist_E.tail<3>().norm(), 1e-12);
}

TEST_F(ControlStackTest, ConstructorValidates) {
  ControllerConfig bad = cfg;
  bad.beta = 1.0;
  EXPECT_THROW(ControlStack(arm, tool, shortPath(p_WR), p_WR, bad), std::invalid_argument);
  EXPECT_THROW(ControlStack(arm, tool, shortPath(p_WR), Eigen::Vector3d(NAN, 0, 0), cfg),
               std::invalid_argument);
}

}  // namespace
}  // namespace rcmsim::control

namespace rcmsim::control {
namespace {

// the servo lead's guard: the largest share of the lead that keeps every joint's acceleration
// and jerk within the fraction of the limits, from the last command
TEST(ServoLeadScale, TheLargestShareWithinTheJerkAndAccelerationBounds) {
  const double dt = 0.001;
  CommandLimits limits;
  limits.velocity = JointVector::Constant(2, 2.0);
  limits.acceleration = JointVector::Constant(2, 10.0);
  limits.jerk = JointVector::Constant(2, 5000.0);
  const JointVector zero = JointVector::Zero(2);
  // from rest, a plan at rest: the lead alone; its jerk l / dt^2 must stay within 0.9 J
  JointVector lead(2);
  lead << 1e-2, -2e-3;  // rad/s: 10000 rad/s^3 of jerk on joint 1 alone
  const double alpha = ControlStack::leadScale(zero, lead, zero, zero, limits, dt, 0.9, -1.0);
  EXPECT_NEAR(alpha, 0.9 * 5000.0 * dt * dt / 1e-2, 1e-12);
  // a small lead passes whole
  EXPECT_EQ(ControlStack::leadScale(zero, 1e-4 * lead, zero, zero, limits, dt, 0.9, -1.0), 1.0);
  // the acceleration binds when the last step's acceleration already holds most of it
  JointVector a_prev(2);
  a_prev << 8.5, 0.0;
  JointVector plan(2);
  plan << 8.5 * dt, 0.0;  // continues at 8.5 rad/s^2, no jerk
  const double room = (0.9 * 10.0 - 8.5) * dt;  // rad/s of lead the acceleration leaves
  const double a2 = ControlStack::leadScale(plan, lead, zero, a_prev, limits, dt, 0.9, -1.0);
  EXPECT_NEAR(a2, room / 1e-2, 1e-12);
  // a plan already past the bound: no share keeps it inside; the last share, or -1
  plan << 9.5 * dt, 0.0;
  EXPECT_EQ(ControlStack::leadScale(plan, lead, zero, a_prev, limits, dt, 0.9, -1.0), -1.0);
  EXPECT_EQ(ControlStack::leadScale(plan, lead, zero, a_prev, limits, dt, 0.9, 0.3), 0.3);
}

}  // namespace
}  // namespace rcmsim::control
