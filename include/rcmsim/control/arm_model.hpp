// Kinematic description of a serial 7-DOF revolute arm, independent of any file format.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>

namespace rcmsim::control {

/// Number of arm joints. The control core uses fixed-size Eigen types so that the per-step
/// path never allocates; the arm is therefore a 7-DOF arm by construction.
constexpr int kArmDof = 7;

using JointVector = Eigen::Matrix<double, kArmDof, 1>;
using ArmJacobian = Eigen::Matrix<double, 6, kArmDof>;
using Twist = Eigen::Matrix<double, 6, 1>;  ///< [v; w], m/s and rad/s

/// One revolute joint: the joint frame J sits at X_PJ in the parent frame P when q = 0, and
/// rotates about axis_J (a unit vector in J) by q.
struct RevoluteJoint {
  std::string name;
  Eigen::Isometry3d X_PJ{Eigen::Isometry3d::Identity()};  ///< pose of J in parent frame at q = 0
  Eigen::Vector3d axis_J{Eigen::Vector3d::UnitZ()};       ///< unit rotation axis, in J
  double q_min{-3.14159};                                  ///< rad, lower position limit
  double q_max{3.14159};                                   ///< rad, upper position limit
  double qd_max{2.0};                                      ///< rad/s, velocity limit (> 0)
};

/// A serial chain from the base B to the flange F. The parent of joint 0 is the base frame,
/// the parent of joint i is the frame of joint i-1; the flange is fixed to the last joint frame.
struct ArmModel {
  std::array<RevoluteJoint, kArmDof> joints{};
  Eigen::Isometry3d X_WB{Eigen::Isometry3d::Identity()};  ///< base pose in the world
  Eigen::Isometry3d X_LF{Eigen::Isometry3d::Identity()};  ///< flange pose in the last joint frame

  /// Throws std::invalid_argument naming the joint and field when a value is unusable
  /// (non-unit axis, q_min >= q_max, qd_max <= 0, non-finite entries).
  void validate() const;

  /// Joint position limits as vectors (rad).
  JointVector lowerLimits() const;
  JointVector upperLimits() const;
  /// Joint velocity limits (rad/s).
  JointVector velocityLimits() const;
  /// True when every q_i lies in [q_min, q_max] (inclusive).
  bool withinLimits(const JointVector& q) const;
};

/// A rigid straight tool fixed to the flange: the tip T sits at length * axis_F from the flange
/// origin, along the unit axis axis_F expressed in the flange frame.
struct ToolModel {
  double length{0.20};                                 ///< m, flange origin to tip
  double radius{0.003};                                ///< m, shaft radius (geometry only)
  Eigen::Vector3d axis_F{Eigen::Vector3d::UnitZ()};    ///< unit tool axis in the flange frame

  /// Tip position in the flange frame, p_FT (m).
  Eigen::Vector3d p_FT() const { return length * axis_F; }
  /// Throws std::invalid_argument when length <= 0, radius <= 0 or axis_F is not unit.
  void validate() const;
};

}  // namespace rcmsim::control
