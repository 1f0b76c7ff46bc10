#include "rcmsim/run/robot_setup.hpp"

#include "rcmsim/description/robot_loader.hpp"
#include "rcmsim/scenario/arm_check.hpp"
#include "rcmsim/scenario/scenario_error.hpp"

namespace rcmsim::run {
namespace {

description::ArmMjcfOptions mjcfOptions(const scenario::Scenario& s, const RobotSetup& r) {
  description::ArmMjcfOptions o;
  o.X_WB = s.robot.base_pose.isometry();
  o.X_TM = s.tool.mount.isometry();
  o.q_servo = r.initial_q;
  o.extra_friction = r.joint_friction;
  o.servo_bandwidth = s.physics.servo_bandwidth;
  // the run's world: see ArmMjcfOptions::collision_geoms; with a patient the clearance is
  // measured on them
  o.collision_geoms = s.patient.enabled;
  return o;
}

}  // namespace

RobotSetup setupRobot(const scenario::Scenario& s, const std::string& model_dir) {
  RobotSetup r;
  description::RobotSource src;
  r.urdf_path = s.robot.urdf_resolved.empty() ? model_dir + "/arm.urdf" : s.robot.urdf_resolved;
  src.urdf_path = r.urdf_path;
  src.base_link = s.robot.base_link;
  src.tip_link = s.robot.tip_link;
  src.package_path = s.robot.package_path_resolved;
  r.description = description::loadRobotDescription(src);
  r.warnings = r.description.warnings;
  const int n = r.description.dof();
  scenario::validateJointLists(s, n, r.urdf_path);

  // placed: base pose, and the flange is the tool mount frame
  r.arm = r.description.arm;
  r.arm.X_WB = s.robot.base_pose.isometry();
  r.arm.X_LF = r.description.arm.X_LF * s.tool.mount.isometry();

  // limits: given, or derived from the URDF's velocity limits
  const control::JointVector v = r.arm.velocityLimits();
  r.acceleration_limits = s.robot.acceleration_limits.size() == n
                              ? s.robot.acceleration_limits
                              : control::JointVector(v / kDefaultAccelerationTime);
  r.jerk_limits = s.robot.jerk_limits.size() == n
                      ? s.robot.jerk_limits
                      : control::JointVector(r.acceleration_limits / kDefaultJerkTime);
  r.joint_friction = s.robot.jointFriction(n);

  // the start configuration
  r.initial_q_auto = s.robot.initial_q_auto;
  if (r.initial_q_auto) {
    control::InitialConfigurationRequest req;
    req.p_WR = s.trocar.position;
    req.n_W = s.trocar.normal.normalized();
    r.auto_result = control::findInitialConfiguration(r.arm, s.toolModel(), req);
    if (!r.auto_result.found) {
      throw scenario::ScenarioError(s.source, "robot.initial_q", "auto: " + r.auto_result.reason);
    }
    r.initial_q = r.auto_result.q;
  } else {
    r.initial_q = s.robot.initial_q;
  }
  scenario::validateAgainstArm(s, r.arm, r.initial_q);

  r.mjcf_options = mjcfOptions(s, r);
  r.mjcf = description::generateArmMjcf(r.description, r.mjcf_options);
  r.warnings.insert(r.warnings.end(), r.mjcf.warnings.begin(), r.mjcf.warnings.end());
  return r;
}

void useMeshStandIns(RobotSetup& r) {
  r.mjcf_options.meshes_as_stand_ins = true;
  r.mjcf = description::generateArmMjcf(r.description, r.mjcf_options);
  r.warnings.insert(r.warnings.end(), r.mjcf.warnings.begin(), r.mjcf.warnings.end());
}

void useCollisionGeoms(RobotSetup& r) {
  r.mjcf_options.collision_geoms = true;
  r.mjcf = description::generateArmMjcf(r.description, r.mjcf_options);
}

}  // namespace rcmsim::run
