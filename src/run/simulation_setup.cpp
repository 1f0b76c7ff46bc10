#include "rcmsim/run/simulation_setup.hpp"

#include <cmath>
#include <cstdio>

#include "rcmsim/control/control_stack.hpp"
#include "rcmsim/control/kinematics.hpp"
#include "rcmsim/scenario/path_points.hpp"
#include "rcmsim/scenario/scenario_error.hpp"
#include "rcmsim/sim/world_loader.hpp"

namespace rcmsim::run {

control::ControllerConfig controllerConfigFor(const scenario::Scenario& s, const RobotSetup& robot) {
  return s.control.controllerConfig(
      control::commandLimitsFor(robot.arm, robot.acceleration_limits, robot.jerk_limits));
}

sim::WorldConfig worldConfigFor(const scenario::Scenario& s, const RobotSetup& robot) {
  sim::WorldConfig w;
  w.timestep = s.physics.timestep;
  w.tool_length = s.tool.length;
  w.tool_radius = s.tool.radius;
  w.incision_W = s.trocar.position;
  w.tissue_normal_W = s.trocar.normal;
  w.trocar_stiffness = s.trocar.stiffness;
  w.trocar_damping = s.trocar.damping;
  w.trocar_normal_stiffness = s.trocar.normalStiffness();
  w.trocar_normal_damping = s.trocar.normalDamping();
  w.trocar_clearance = s.trocar.clearance;
  w.q_initial = robot.initial_q;
  w.arm_assets = robot.mjcf.assets;
  w.arm_bodies = robot.mjcf.bodies;
  w.arm_actuators = robot.mjcf.actuators;
  if (s.patient.enabled) w.patient = scenario::patientGeometry(s);
  // what the overview camera frames: the arm at its start, the tool, the path and the patient
  control::KinematicsData kin;
  control::forwardKinematics(robot.arm, robot.initial_q, kin);
  w.scene_points_W.push_back(robot.arm.X_WB.translation());
  for (int i = 0; i < robot.arm.dof; ++i) w.scene_points_W.push_back(kin.X_WJ[i].translation());
  w.scene_points_W.push_back(kin.X_WF.translation());
  w.scene_points_W.push_back(kin.X_WF * s.toolModel().p_FT());
  w.scene_points_W.push_back(s.trocar.position);
  try {
    for (const Eigen::Vector3d& p : scenario::pathPointsWorld(s)) w.scene_points_W.push_back(p);
  } catch (const std::exception&) {
    // a path the scenario checks report on its own
  }
  if (w.patient) {
    const control::PatientGeometry& g = *w.patient;
    const Eigen::Vector3d c = g.tableCentreP(), h = g.tableHalfSize();
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) {
        w.scene_points_W.push_back(g.X_WP * Eigen::Vector3d(c.x() + sx * h.x(), c.y() + sy * h.y(), 0.0));
      }
    }
    w.scene_points_W.push_back(g.X_WP * Eigen::Vector3d(0.0, 0.0, g.abdomen_semi_axes.z()));
  }
  return w;
}

sim::MjModelPtr loadScenarioWorld(const std::string& template_path, const scenario::Scenario& s,
                                  const RobotSetup& robot) {
  try {
    return sim::loadWorld(template_path, worldConfigFor(s, robot));
  } catch (const sim::WorldError& e) {
    // a mesh MuJoCo cannot compile (degenerate, too small a volume, ...) must not end the run
    if (robot.mjcf.assets.empty() || std::string(e.what()).find("mesh") == std::string::npos) throw;
    RobotSetup fallback = robot;
    useMeshStandIns(fallback);
    std::fprintf(stderr, "rcmsim: warning: %s; every mesh of the arm is replaced by a capsule\n", e.what());
    return sim::loadWorld(template_path, worldConfigFor(s, fallback));
  }
}

std::unique_ptr<control::Controller> makeController(const ControllerContext& c) {
  return std::make_unique<control::ControlStack>(c.arm, c.tool, c.path, c.p_WR, c.config);
}

void checkStepBudget(const scenario::Scenario& s, std::optional<double> max_sim_time,
                     long long max_steps) {
  const double t_end = max_sim_time ? std::min(*max_sim_time, s.duration) : s.duration;
  const double steps = std::floor(t_end / s.control.period + 1e-9) + 1.0;
  if (steps > static_cast<double>(max_steps)) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%.6g s at control.period %.6g s is %.4g control steps, over the budget of %lld "
                  "(rcmsim run --max-steps N raises it)",
                  t_end, s.control.period, steps, max_steps);
    throw scenario::ScenarioError(s.source, "duration", buf);
  }
}

}  // namespace rcmsim::run
