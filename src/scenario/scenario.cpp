#include "rcmsim/scenario/scenario.hpp"

#include <cmath>

#include "checker.hpp"
#include "settings.hpp"
#include "message_format.hpp"
#include "rcmsim/scenario/enum_names.hpp"
#include "rcmsim/scenario/path_points.hpp"
#include "rcmsim/scenario/scenario_error.hpp"

namespace rcmsim::scenario {
namespace {

using detail::formatNumber;

using detail::Checker;

bool isSafeNameChar(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.' || c == '-';
}

}  // namespace

void Scenario::validate() const {
  const Checker c(*this);

  // name: a safe file-name token
  bool safe = !name.empty() && name != "." && name != "..";
  for (char ch : name) safe = safe && isSafeNameChar(ch);
  if (!safe) c.fail("name", "'" + name + "' must be a file-name token [A-Za-z0-9_.-]+");

  c.positive("duration", duration, "s");

  // control: gains and the discrete-time stability of each first-order loop
  detail::checkSettings(c, "control", detail::controlSettings(), control, control.period);

  // physics: the control period is a whole number of MuJoCo steps
  detail::checkSettings(c, "physics", detail::physicsSettings(), physics, control.period);
  if (physics.timestep > 0.0 && physics.servo_bandwidth * physics.timestep > 10.0 + 1e-12) {
    c.fail("physics.servo_bandwidth",
           formatNumber(physics.servo_bandwidth) + " rad/s must be <= 10 / physics.timestep = " +
               formatNumber(10.0 / physics.timestep) + " rad/s");
  }
  if (mode == Mode::kDynamic) {
    const double ratio = control.period / physics.timestep;
    if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6 * ratio) {
      c.fail("physics.timestep", formatNumber(physics.timestep) + " s must divide control.period " +
                                     formatNumber(control.period) + " s a whole number of times");
    }
  }

  // the lengths of the per-joint lists are checked against the arm (arm_check.cpp)
  if (!robot.initial_q_auto) {
    for (int i = 0; i < robot.initial_q.size(); ++i) {
      c.finite("robot.initial_q[" + std::to_string(i) + "]", robot.initial_q[i], "rad");
    }
  }
  for (int i = 0; i < robot.acceleration_limits.size(); ++i) {
    c.positive("robot.limits.acceleration[" + std::to_string(i) + "]",
               robot.acceleration_limits[i], "rad/s^2");
  }
  for (int i = 0; i < robot.jerk_limits.size(); ++i) {
    c.positive("robot.limits.jerk[" + std::to_string(i) + "]", robot.jerk_limits[i], "rad/s^3");
  }
  c.finiteVector("robot.base_pose.xyz", robot.base_pose.xyz, "m");
  c.finiteVector("robot.base_pose.rpy", robot.base_pose.rpy, "rad");
  c.finiteVector("tool.mount.xyz", tool.mount.xyz, "m");
  c.finiteVector("tool.mount.rpy", tool.mount.rpy, "rad");

  detail::checkSettings(c, "tool", detail::toolSettings(), tool, control.period);
  if (!(tool.radius < tool.length)) {
    c.fail("tool.radius", formatNumber(tool.radius) + " must be < tool.length " +
                              formatNumber(tool.length) + " m");
  }

  // trocar
  detail::checkSettings(c, "trocar", detail::trocarSettings(), trocar, control.period);
  if (!(trocar.normal.norm() > 1e-9)) {
    c.fail("trocar.normal", detail::formatVector(trocar.normal) + " must be a non-zero vector");
  }

  // disturbances and sensing (docs/disturbances.md)
  c.inRange("robot.joint_friction", robot.joint_friction_all, 0.0, 50.0, "N m");
  for (int i = 0; i < robot.joint_friction.size(); ++i) {
    c.inRange("robot.joint_friction[" + std::to_string(i) + "]", robot.joint_friction[i], 0.0,
              50.0, "N m");
  }
  detail::checkSettings(c, "disturbance", detail::disturbanceSettings(), disturbance,
                        control.period);
  detail::checkSettings(c, "sensing", detail::sensingSettings(), sensing, control.period);
  {
    const double n = sensing.trocar_delay / control.period;
    if (std::abs(n - std::round(n)) > 1e-6 * std::max(1.0, n)) {
      c.fail("sensing.trocar_delay", formatNumber(sensing.trocar_delay) +
                                         " s must be a whole number of control.period " +
                                         formatNumber(control.period) + " s");
    }
  }
  if (control.incision_estimate == IncisionEstimate::kMeasured &&
      sensing.trocar_filter < 2.0 * control.period) {
    c.fail("sensing.trocar_filter", formatNumber(sensing.trocar_filter) +
                                        " s must be at least 2 control periods (" +
                                        formatNumber(2.0 * control.period) + " s)");
  }
  c.inRange("sensing.joint_filter_cutoff", sensing.joint_filter_cutoff, 0.0, 0.5 / control.period,
            "Hz (0: off; at most the Nyquist frequency 0.5 / control.period)");
  if (seed < 0) c.fail("seed", std::to_string(seed) + " must be an integer >= 0");
  if (mode == Mode::kKinematic) {
    // the kinematic plant has no trocar body and no joint dynamics
    const auto dynamicOnly = [&](const std::string& key, bool set) {
      if (set) c.fail(key, "needs mode: dynamic (the kinematic plant has no trocar or joint dynamics)");
    };
    dynamicOnly("disturbance.trocar_motion.amplitude", disturbance.trocar_motion.active());
    dynamicOnly("control.incision_estimate",
                control.incision_estimate == IncisionEstimate::kMeasured);
    dynamicOnly("robot.joint_friction", robot.hasJointFriction());
  }
  if (control.incision_estimate == IncisionEstimate::kNominal) {
    const auto measuredOnly = [&](const std::string& key, bool set) {
      if (set) c.fail(key, "is read only with control.incision_estimate: measured");
    };
    measuredOnly("sensing.trocar_delay", sensing.trocar_delay != 0.0);
    measuredOnly("sensing.trocar_noise_std", sensing.trocar_noise_std != 0.0);
  }

  detail::checkSettings(c, "watchdog", detail::watchdogSettings(), watchdog, control.period);

  // output
  detail::checkSettings(c, "output", detail::outputSettings(), output, control.period);

  // expect thresholds
  detail::checkSettings(c, "expect", detail::expectSettings(), expect, control.period);

  // path: generator parameters, then the geometry of the resulting polyline
  c.nonNegative("path.corner_radius", path.corner_radius, "m");
  if (path.type == PathType::kHelix || path.type == PathType::kCircle) {
    c.positive("path.entry_depth", path.helix.entry_depth, "m");
    c.positive("path.radius", path.helix.radius, "m");
    if (path.type == PathType::kHelix) c.positive("path.pitch", path.helix.pitch, "m per turn");
    c.positive("path.turns", path.helix.turns, "turns");
    if (path.helix.points_per_turn < 3) {
      c.fail("path.points_per_turn", std::to_string(path.helix.points_per_turn) + " must be >= 3");
    }
    if (path.helix.turns * path.helix.points_per_turn > 1e6) {
      c.fail("path.turns", formatNumber(path.helix.turns) + " turns at " +
                               std::to_string(path.helix.points_per_turn) +
                               " points per turn must give <= 1e6 points");
    }
  }
  (void)pathPointsTrocar(*this);
}

Eigen::Isometry3d PoseConfig::isometry() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = xyz;
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return X;
}

control::JointVector RobotConfig::jointFriction(int dof) const {
  if (joint_friction.size() == dof) return joint_friction;
  return control::JointVector::Constant(dof, joint_friction_all);
}

control::ToolModel Scenario::toolModel() const {
  control::ToolModel t;
  t.length = tool.length;
  t.radius = tool.radius;
  t.axis_F = Eigen::Vector3d::UnitZ();
  return t;
}

const char* toString(Mode v) { return enumName(v); }
const char* toString(KinematicIntegration v) { return enumName(v); }
const char* toString(NullspaceMethod v) { return enumName(v); }
const char* toString(PhysicsIntegrator v) { return enumName(v); }
const char* toString(IncisionEstimate v) { return enumName(v); }
const char* toString(PathFrame v) { return enumName(v); }
const char* toString(PathType v) { return enumName(v); }
const char* toString(CameraView v) { return enumName(v); }

}  // namespace rcmsim::scenario
