// Small SO(3)/SE(3) helpers used by the task controller and the kinematic plant. No allocation.
#pragma once

#include <Eigen/Geometry>

#include "rcmsim/control/arm_model.hpp"

namespace rcmsim::control {

/// Returns the skew-symmetric matrix [x] such that [x] * y = x.cross(y).
Eigen::Matrix3d skew(const Eigen::Vector3d& x);

/// Returns the SE(3) exponential of the body twist tau = [v; w] (m/s, rad/s) applied for dt
/// seconds: the relative pose X_AB of the frame B reached by a frame A moving with the constant
/// twist tau expressed in its own (moving) frame. Exact for any rotation angle.
Eigen::Isometry3d se3Exp(const Twist& tau, double dt);

/// Returns the rotation vector (axis * angle, rad) of the rotation matrix R, angle in [0, pi].
Eigen::Vector3d so3Log(const Eigen::Matrix3d& R);

}  // namespace rcmsim::control
