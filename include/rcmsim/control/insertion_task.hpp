// The second task of the insertion phase: move the tip at a desired velocity about the pivot.
#pragma once

#include <Eigen/Geometry>

#include "rcmsim/control/arm_model.hpp"

namespace rcmsim::control {

/// Sign of the angular velocity in eq (15). AsPrinted exists only for the negative test that
/// shows the paper's printed sign makes the shaft slide sideways at the incision point.
enum class InsertionSign {
  Corrected,  ///< w = +(p x TR)/|TR|^2, consistent with eq (14)
  AsPrinted,  ///< w = -(p x TR)/|TR|^2, as printed in eq (15): wrong
};

/// Result codes of InsertionTask::twist().
enum class InsertionStatus {
  Ok,              ///< full solution of eqs (15)-(18)
  TipAtIncision,   ///< |TR| < min_depth: only the axial part of v_t is commanded, w = 0
  TipBesideAxis,   ///< |a.TR| < min_axial_cosine |TR|: gamma undefined, zero twist returned
  NonFinite,       ///< an input is not finite: zero twist returned
};

/// Geometric solution of the insertion phase (paper eqs 10-18, with the corrected sign of eq 15).
/// Given the desired tip velocity v_t, all in the flange frame E:
///   gamma = -(v_t . TR)/(a . TR)      (eq 17; not the approach gain)
///   p     = v_t + gamma a             (the part of v_t orthogonal to TR)
///   w     = (p x TR)/|TR|^2           (eq 15 with the corrected sign)
///   v     = v_t - w x ET              (eq 18)
/// Then the tip moves at exactly v_t and the tool point at R moves at -gamma a, i.e. only along
/// the tool axis: no lateral sliding at the incision. Singular for |TR| -> 0 and a.TR -> 0;
/// both are guarded (see InsertionStatus). No allocation.
class InsertionTask {
 public:
  /// Returns the flange twist [v_E; w_E] (m/s, rad/s) for the tip velocity v_t_E (m/s), the
  /// vectors TR_E = R - T and ET_E = T - E (m), and the unit tool axis a_E, all in E.
  static Twist twist(const Eigen::Vector3d& v_t_E, const Eigen::Vector3d& TR_E,
                     const Eigen::Vector3d& ET_E, const Eigen::Vector3d& a_E, double min_depth,
                     double min_axial_cosine, InsertionStatus& status,
                     InsertionSign sign = InsertionSign::Corrected);
};

}  // namespace rcmsim::control
