#include "rcmsim/control/kinematics.hpp"

namespace rcmsim::control {

void forwardKinematics(const ArmModel& model, const JointVector& q, KinematicsData& data) {
  // chain the fixed joint origins and the joint rotations from the base outwards
  Eigen::Isometry3d X_WP = model.X_WB;
  for (int i = 0; i < kArmDof; ++i) {
    const RevoluteJoint& j = model.joints[i];
    Eigen::Isometry3d X_WJ = X_WP * j.X_PJ;
    X_WJ.linear() = X_WJ.linear() * Eigen::AngleAxisd(q[i], j.axis_J).toRotationMatrix();
    data.X_WJ[i] = X_WJ;
    X_WP = X_WJ;
  }
  data.X_WF = X_WP * model.X_LF;
}

void pointJacobianWorld(const ArmModel& model, const KinematicsData& data,
                        const Eigen::Vector3d& p_FP, ArmJacobian& J_W) {
  // column i: [z_i x (p_WP - o_i); z_i] for a revolute joint with world axis z_i at origin o_i
  const Eigen::Vector3d p_WP = data.X_WF * p_FP;
  for (int i = 0; i < kArmDof; ++i) {
    const Eigen::Vector3d z_W = data.X_WJ[i].linear() * model.joints[i].axis_J;
    const Eigen::Vector3d o_W = data.X_WJ[i].translation();
    J_W.block<3, 1>(0, i) = z_W.cross(p_WP - o_W);
    J_W.block<3, 1>(3, i) = z_W;
  }
}

void flangeJacobianFlange(const ArmModel& model, const KinematicsData& data, ArmJacobian& J_E) {
  // the world Jacobian of the flange origin, rotated into the flange frame
  ArmJacobian J_W;
  pointJacobianWorld(model, data, Eigen::Vector3d::Zero(), J_W);
  const Eigen::Matrix3d R_EW = data.X_WF.linear().transpose();
  J_E.topRows<3>().noalias() = R_EW * J_W.topRows<3>();
  J_E.bottomRows<3>().noalias() = R_EW * J_W.bottomRows<3>();
}

Eigen::Vector3d toolTipWorld(const KinematicsData& data, const ToolModel& tool) {
  return data.X_WF * tool.p_FT();
}

Eigen::Vector3d toolAxisWorld(const KinematicsData& data, const ToolModel& tool) {
  return data.X_WF.linear() * tool.axis_F;
}

}  // namespace rcmsim::control
