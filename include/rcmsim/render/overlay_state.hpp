// The per-frame values printed in the video overlay.
#pragma once

#include <Eigen/Core>

namespace rcmsim::render {

/// Values shown in the text overlay and the live error plot of a frame.
///
/// Errors are given in metres and printed in micrometres ("um": MuJoCo's bitmap font has no
/// micro sign) below 1 mm and in millimetres above. p_WT (m, world) feeds the tool-tip trace.
struct OverlayState {
  double t_s{0.0};           ///< s, simulated time
  const char* phase{""};     ///< controller phase name, e.g. "approach", "insertion"
  double rcm_error_m{0.0};   ///< m, distance of the tool axis from the incision point
  double path_error_m{0.0};  ///< m, distance of the tool tip from the reference path
  Eigen::Vector3d p_WT{Eigen::Vector3d::Zero()};  ///< m, tool tip position in world
  /// the arm's nearest pair to the patient or table (a scenario with a patient)
  bool has_clearance{false};
  double clearance_m{0.0};                               ///< m, its distance
  Eigen::Vector3d clearance_a_W{Eigen::Vector3d::Zero()};  ///< m, world: the arm's point
  Eigen::Vector3d clearance_b_W{Eigen::Vector3d::Zero()};  ///< m, world: the obstacle's point
};

/// Writes a length in metres as "12.3 um" (below 1 mm) or "1.234 mm" into buf (no allocation).
void formatLengthUm(double length_m, char* buf, int buf_size);

}  // namespace rcmsim::render
