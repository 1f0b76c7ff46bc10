// The second task of the approach phase: bring the tool tip to the incision point.
#pragma once

#include <Eigen/Geometry>

#include "rcmsim/control/arm_model.hpp"

namespace rcmsim::control {

/// Point tracking of the approach phase (paper eqs 32-33): the flange twist that moves the tip at
/// v_T = gain * TR, i.e. makes |TR| decay as exp(-gain t) for a fixed incision point. The twist
/// is the pure translation [gain * TR_E; 0]; ControlStack projects it in the alignment task's
/// null space, where it is unchanged once the tool points at R (TR is then along u).
class ApproachTask {
 public:
  /// Returns the flange twist [v_E; w_E] (m/s, rad/s) for TR_E = R - T in E (m) and gain (1/s).
  static Twist twist(const Eigen::Vector3d& TR_E, double gain);

  /// Returns the flange twist (m/s, rad/s, in E) that turns the tool axis a_E towards the unit
  /// entry direction d_E (the path's first segment) by a rotation about the incision point R:
  /// w = gain * (a x d), v = -w x ER. Rotations about R lie in the alignment task's null space,
  /// so this term never disturbs the alignment; it makes the angle between a and d decay as
  /// exp(-gain t) (for small angles), so that the insertion starts along the path.
  static Twist entryAlignmentTwist(const Eigen::Vector3d& a_E, const Eigen::Vector3d& d_E,
                                   const Eigen::Vector3d& ER_E, double gain);
};

}  // namespace rcmsim::control
