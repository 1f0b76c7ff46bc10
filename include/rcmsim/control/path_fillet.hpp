// Rounding the corners of a polyline with circular arcs (fillets).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace rcmsim::control {

/// Returns the polyline `points` (m) with every interior corner replaced by a circular arc of
/// radius `radius` (m) tangent to both segments, sampled at most `max_step_angle` (rad) apart.
/// The tangent length r tan(theta/2) of a corner of turning angle theta is capped at half of each
/// adjacent segment, which shrinks the radius of that corner. The first and last points are
/// kept; radius 0 returns the points unchanged. The result has no zero-length segment when the
/// input has none. Throws std::invalid_argument for a negative or non-finite radius or step.
///
/// Why: a sharp corner asks for a step change of the tip velocity's direction. Through the
/// pivot, that is a step of the tool's angular velocity, which a real (or simulated) arm's
/// velocity servos cannot follow without a transient RCM error; an arc of radius r limits the
/// rate of turn to v_tissue / r.
std::vector<Eigen::Vector3d> filletCorners(const std::vector<Eigen::Vector3d>& points, double radius,
                                           double max_step_angle = 0.087);

}  // namespace rcmsim::control
