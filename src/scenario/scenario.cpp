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

}  // namespace

void Scenario::validate() const {
  const Checker c(*this);

  // name, mode, duration, seed
  detail::checkSettings(c, "", detail::topLevelSettings(), *this, control.period);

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

  // robot: the lengths of the per-joint lists are checked against the arm (arm_check.cpp)
  detail::checkSettings(c, "robot", detail::robotSettings(), robot, control.period);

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
  {
    // the tracker's stability: 2 periods (second order, tracker), 4 (third order, measured)
    const double periods = control.incision_estimate == IncisionEstimate::kMeasured ? 4.0 : 2.0;
    if (tracksIncision(control.incision_estimate) &&
        sensing.trocar_filter < periods * control.period) {
      c.fail("sensing.trocar_filter",
             formatNumber(sensing.trocar_filter) + " s must be at least " +
                 formatNumber(periods) + " control periods (" +
                 formatNumber(periods * control.period) + " s) with control.incision_estimate: " +
                 toString(control.incision_estimate));
    }
    if (control.incision_estimate == IncisionEstimate::kMeasured &&
        sensing.trocarFeedforwardFilter() < 4.0 * control.period) {
      c.fail("sensing.trocar_feedforward_filter",
             formatNumber(sensing.trocarFeedforwardFilter()) + " s must be at least 4 control periods (" +
                 formatNumber(4.0 * control.period) + " s)");
    }
  }
  if (usesBreathModel(*this)) {
    // the polynomial trackers' keys do nothing with the breath model: say so, not ignore them
    const auto trackerOnly = [&](const std::string& key, bool set) {
      if (set) {
        c.fail(key, "is not used with the breath model (control.incision_estimate: measured, a "
                    "noisy reading and sensing.ventilator_rate > 0): set sensing.breathing_filter, "
                    "or sensing.ventilator_rate: 0 for the polynomial trackers");
      }
    };
    trackerOnly("sensing.trocar_filter", sensing.trocar_filter != SensingConfig{}.trocar_filter);
    trackerOnly("sensing.trocar_feedforward_filter",
                sensing.trocar_feedforward_filter.has_value() &&
                    *sensing.trocar_feedforward_filter !=
                        sensing.withoutFeedforwardFilter().trocarFeedforwardFilter());
    // the breath model's observer: at least 4 periods, and a breath it can sample
    if (sensing.breathing_filter < 4.0 * control.period) {
      c.fail("sensing.breathing_filter", formatNumber(sensing.breathing_filter) +
                                             " s must be at least 4 control periods (" +
                                             formatNumber(4.0 * control.period) + " s)");
    }
    c.inRange("sensing.ventilator_rate", ventilatorRate(*this), 0.0, 0.25 / control.period,
              "Hz (0: no breath model; below a quarter of the control rate 1 / control.period)");
  }
  c.inRange("sensing.joint_filter_cutoff", sensing.jointFilterCutoff(), 0.0, 0.5 / control.period,
            "Hz (0: off; at most the Nyquist frequency 0.5 / control.period)");
  if (mode == Mode::kKinematic) {
    // the kinematic plant has no trocar body and no joint dynamics
    const auto dynamicOnly = [&](const std::string& key, bool set) {
      if (set) c.fail(key, "needs mode: dynamic (the kinematic plant has no trocar or joint dynamics)");
    };
    dynamicOnly("disturbance.trocar_motion.amplitude", disturbance.trocar_motion.active());
    dynamicOnly("control.incision_estimate", tracksIncision(control.incision_estimate));
    dynamicOnly("robot.joint_friction", robot.hasJointFriction());
  }
  if (control.incision_estimate == IncisionEstimate::kNominal) {
    const auto measuredOnly = [&](const std::string& key, bool set) {
      if (set) c.fail(key, "is read only with control.incision_estimate: measured or tracker");
    };
    measuredOnly("sensing.trocar_delay", sensing.trocar_delay != 0.0);
    measuredOnly("sensing.trocar_noise_std", sensing.trocar_noise_std != 0.0);
  }
  if (control.incision_estimate != IncisionEstimate::kMeasured) {
    const auto forceOnly = [&](const std::string& key, bool set) {
      if (set) c.fail(key, "is read only with control.incision_estimate: measured");
    };
    forceOnly("sensing.wrist_force_noise_std", sensing.wrist_force_noise_std != 0.0);
    forceOnly("sensing.wall_stiffness_scale", sensing.wall_stiffness_scale != 1.0);
    forceOnly("sensing.wrist_force_filter", sensing.wrist_force_filter != 0.05);
    forceOnly("sensing.breathing_filter", sensing.breathing_filter != SensingConfig{}.breathing_filter);
    // the value a scenario file holds after toYaml() is the default's: not a choice
    forceOnly("sensing.trocar_feedforward_filter",
              sensing.trocar_feedforward_filter.has_value() &&
                  *sensing.trocar_feedforward_filter != sensing.withoutFeedforwardFilter().trocarFeedforwardFilter());
  }

  detail::checkSettings(c, "watchdog", detail::watchdogSettings(), watchdog, control.period);
  detail::checkSettings(c, "patient", detail::patientSettings(), patient, control.period);
  if (!patient.enabled && expect.clearance_min) {
    c.fail("expect.clearance_min", "needs patient.enabled: true (there is nothing to keep clear of)");
  }

  // output
  detail::checkSettings(c, "output", detail::outputSettings(), output, control.period);

  // expect thresholds
  detail::checkSettings(c, "expect", detail::expectSettings(), expect, control.period);

  // path: generator parameters, then the geometry of the resulting polyline
  detail::checkSettings(c, "path", detail::pathSettings(), path, control.period);
  if ((path.type == PathType::kHelix || path.type == PathType::kCircle) &&
      path.helix.turns * path.helix.points_per_turn > 1e6) {
    c.fail("path.turns", formatNumber(path.helix.turns) + " turns at " +
                             std::to_string(path.helix.points_per_turn) +
                             " points per turn must give <= 1e6 points");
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

double ventilatorRate(const Scenario& s) {
  return s.sensing.ventilator_rate.value_or(s.disturbance.trocar_motion.frequency);
}

bool usesBreathModel(const Scenario& s) {
  return s.control.incision_estimate == IncisionEstimate::kMeasured &&
         s.sensing.incisionReadingNoisy() && ventilatorRate(s) > 0.0;
}

control::PatientGeometry patientGeometry(const Scenario& s) {
  control::PatientGeometry g;
  g.X_WP = s.robot.base_pose.isometry() * s.patient.pose.isometry();
  g.table_size = s.patient.table_size;
  g.table_offset_P = s.patient.table_offset;
  g.abdomen_semi_axes = s.patient.abdomen_size;
  return g;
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
