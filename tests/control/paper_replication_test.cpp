// Replication of the paper's experiment (§3.2) in the kinematic closed loop.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "closed_loop_support.hpp"

namespace rcmsim::control {
namespace {

struct RunFigures {
  test::Stats path_error, rcm_error, path_error_approach;
  int approach_steps{0}, insertion_steps{0}, tip_at_incision_steps{0};
  double final_progress{0.0};
  bool finite{true}, reached_end{false};
  double max_global_vs_window{0.0};
};

RunFigures runReplication(PlantMode mode) {
  const ArmModel arm = test::loadArm();
  const ToolModel tool = test::defaultTool();
  const Eigen::Vector3d p_WR = test::defaultIncision();
  const ControllerConfig cfg;  // the paper's values are the defaults
  const double dt = 0.1;       // s, the paper's sample time
  const JointVector q0 = test::defaultQ();

  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  EXPECT_TRUE(test::approachDryRun(arm, tool, p_WR, cfg, mode, q0, dt, a_W));
  const std::vector<Eigen::Vector3d> pts = test::replicationPathPoints(p_WR, a_W);
  // the path lies in a spherical workspace below the incision (R at the top of the sphere)
  for (const Eigen::Vector3d& p : pts) EXPECT_LE((p - (p_WR + 0.03 * a_W)).norm(), 0.03 + 1e-12);
  ControlStack stack(arm, tool, Path(pts), p_WR, cfg);
  KinematicPlant plant(arm, mode);
  std::vector<test::StepRecord> log;
  EXPECT_TRUE(test::runLoop(stack, plant, q0, dt, 2000, log));

  // optional per-step CSV: RCMSIM_REPLICATION_CSV=<prefix> writes <prefix>_<mode>.csv
  if (const char* prefix = std::getenv("RCMSIM_REPLICATION_CSV")) {
    std::ofstream csv(std::string(prefix) + (mode == PlantMode::Pose ? "_pose.csv" : "_joint.csv"));
    csv << "t_s,phase,status,e1_norm,rcm_error_m,path_error_m,progress,tip_to_incision_m,"
           "p_WT_x_m,p_WT_y_m,p_WT_z_m,velocity_scale\n";
    csv.precision(12);
    for (std::size_t k = 0; k < log.size(); ++k) {
      const ControlStepResult& o = log[k].out;
      csv << k * dt << ',' << toString(o.phase) << ',' << toString(o.status) << ',' << o.e1_norm << ','
          << o.rcm_error_m << ',' << o.path_error_m << ',' << o.path_progress << ',' << o.tip_to_incision_m
          << ',' << o.p_WT.x() << ',' << o.p_WT.y() << ',' << o.p_WT.z() << ',' << o.velocity_scale << '\n';
    }
  }

  RunFigures f;
  std::vector<double> path_err, rcm_err;
  for (const test::StepRecord& r : log) {
    const ControlStepResult& o = r.out;
    f.finite = f.finite && o.qd_cmd.allFinite() && o.twist_E.allFinite() && std::isfinite(o.e1_norm) &&
               std::isfinite(o.rcm_error_m) && std::isfinite(o.path_error_m) && o.p_WT.allFinite();
    if (o.phase == Phase::Approach) ++f.approach_steps;
    if (o.phase == Phase::Insertion) {
      ++f.insertion_steps;
      path_err.push_back(o.path_error_m);
      rcm_err.push_back(o.rcm_error_m);
      f.max_global_vs_window = std::max(f.max_global_vs_window, std::abs(o.path_error_m - r.path_error_global));
      if (o.status == ControlStatus::TipAtIncision) ++f.tip_at_incision_steps;
    }
    f.final_progress = o.path_progress;
    f.reached_end = (o.phase == Phase::Done);
  }
  f.path_error = test::statsOf(path_err);
  f.rcm_error = test::statsOf(rcm_err);
  return f;
}

void print(const char* name, const RunFigures& f) {
  std::printf("[%s] approach %d steps, insertion %d steps (%d axial-only), progress %.4f, end %d\n", name,
              f.approach_steps, f.insertion_steps, f.tip_at_incision_steps, f.final_progress, f.reached_end);
  std::printf("[%s] path error: std %.6f mm, mean %.6f mm, max %.6f mm\n", name, f.path_error.stddev * 1e3,
              f.path_error.mean * 1e3, f.path_error.max * 1e3);
  std::printf("[%s] RCM error:  std %.6f um, mean %.6f um, max %.6f um\n", name, f.rcm_error.stddev * 1e6,
              f.rcm_error.mean * 1e6, f.rcm_error.max * 1e6);
}

TEST(PaperReplication, PoseModeMeetsThePapersFigures) {
  const RunFigures f = runReplication(PlantMode::Pose);
  print("pose", f);
  EXPECT_TRUE(f.finite);
  EXPECT_TRUE(f.reached_end);
  EXPECT_GT(f.insertion_steps, 100);
  // the paper's figures are 0.026 mm and "about zero"; a regression band of 1.5x what this
  // replication measures (0.00773 mm and 0.821 um) guards the replication itself
  EXPECT_LE(f.path_error.stddev, 0.0116e-3);
  EXPECT_LE(f.rcm_error.max, 1e-6);  // target: RCM error <= 1 um (1.5x would exceed it)
  EXPECT_LT(f.max_global_vs_window, 1e-12);  // the window search found the global nearest point
}

TEST(PaperReplication, JointModeFiguresForComparison) {
  const RunFigures f = runReplication(PlantMode::Joint);
  print("joint", f);
  EXPECT_TRUE(f.finite);
  EXPECT_TRUE(f.reached_end);
  // joint-space Euler: the RCM error is second order in the rotation per step; 1.5x the
  // measured 15.1 um and 0.00916 mm
  EXPECT_LT(f.rcm_error.max, 22.7e-6);
  EXPECT_LE(f.path_error.stddev, 0.0138e-3);
}

}  // namespace
}  // namespace rcmsim::control
