// The trocar frame R: origin at the incision point, +z along the outward tissue normal. One
// definition for the whole project: the world model (sim) and the scenario paths both use it.
#pragma once

#include <Eigen/Geometry>

namespace rcmsim::control {

/// Below this norm (of the world x-axis projected onto the tissue plane) the x-axis is taken as
/// parallel to the normal and the world y-axis is projected instead.
constexpr double kTrocarFrameParallelTolerance = 1e-6;

/// Returns X_WR, the pose of the trocar frame R in the world: origin p_WR (m, the incision point),
/// z_R = normal_W / |normal_W| (outward, towards the robot), x_R = the world x-axis projected onto
/// the tissue plane and normalised, or the projected world y-axis when x is parallel to the normal
/// (projected norm < kTrocarFrameParallelTolerance), y_R = z_R x x_R.
/// Precondition: normal_W is finite and non-zero (throws std::invalid_argument otherwise).
Eigen::Isometry3d trocarFrameWorld(const Eigen::Vector3d& p_WR, const Eigen::Vector3d& normal_W);

}  // namespace rcmsim::control
