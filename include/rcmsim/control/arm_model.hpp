// Kinematic description of a serial 6- or 7-DOF revolute arm, independent of any file format.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>

namespace rcmsim::control {

/// Bounds on the number of arm joints. The alignment takes 2 DOF and the tip path 3, so 5 would
/// leave no margin; 6 is the fewest the controller accepts. The control core uses Eigen types
/// with a dynamic size bounded by kMaxArmDof: their storage is inline (never on the heap), so
/// the per-step path does not allocate whatever the arm's joint count.
constexpr int kMinArmDof = 6;
constexpr int kMaxArmDof = 7;

/// One entry per arm joint (size ArmModel::dof), rad, rad/s, ... Inline storage, no heap.
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxArmDof, 1>;
/// A joint-space matrix of at most kMaxArmDof x kMaxArmDof (no heap allocation).
using JointMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxArmDof, kMaxArmDof>;
/// 6 x dof Jacobian, inline storage.
using ArmJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxArmDof>;
/// dof x 6 (a pseudo-inverse of an ArmJacobian), inline storage.
using ArmJacobianInverse = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::ColMajor, kMaxArmDof, 6>;
/// dof x 3, inline storage.
using JointByTip = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor, kMaxArmDof, 3>;
using Twist = Eigen::Matrix<double, 6, 1>;  ///< [v; w], m/s and rad/s

/// One revolute joint: the joint frame J sits at X_PJ in the parent frame P when q = 0, and
/// rotates about axis_J (a unit vector in J) by q. A continuous joint (URDF "continuous") has
/// no position limit: q_min = -inf and q_max = +inf.
struct RevoluteJoint {
  std::string name;
  Eigen::Isometry3d X_PJ{Eigen::Isometry3d::Identity()};  ///< pose of J in parent frame at q = 0
  Eigen::Vector3d axis_J{Eigen::Vector3d::UnitZ()};       ///< unit rotation axis, in J
  double q_min{-3.14159};                                  ///< rad, lower position limit
  double q_max{3.14159};                                   ///< rad, upper position limit
  double qd_max{2.0};                                      ///< rad/s, velocity limit (> 0)
  bool continuous{false};                                  ///< no position limit

  /// True when the joint has finite position limits.
  bool limited() const { return !continuous; }
};

/// A serial chain from the base B to the flange F. The parent of joint 0 is the base frame,
/// the parent of joint i is the frame of joint i-1; the flange is fixed to the last joint frame.
/// Only joints[0 .. dof-1] are used.
struct ArmModel {
  int dof{kMaxArmDof};                       ///< number of joints, kMinArmDof..kMaxArmDof
  std::array<RevoluteJoint, kMaxArmDof> joints{};
  Eigen::Isometry3d X_WB{Eigen::Isometry3d::Identity()};  ///< base pose in the world
  Eigen::Isometry3d X_LF{Eigen::Isometry3d::Identity()};  ///< flange pose in the last joint frame

  /// Throws std::invalid_argument naming the joint and field when a value is unusable
  /// (dof outside 6..7, non-unit axis, q_min >= q_max, qd_max <= 0, non-finite entries).
  void validate() const;

  /// Joint position limits as vectors (rad).
  JointVector lowerLimits() const;
  JointVector upperLimits() const;
  /// Joint velocity limits (rad/s).
  JointVector velocityLimits() const;
  /// True when q has dof entries and every q_i lies in [q_min, q_max] (inclusive).
  bool withinLimits(const JointVector& q) const;
  /// A zero vector of dof entries.
  JointVector zeroJoints() const { return JointVector::Zero(dof); }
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
