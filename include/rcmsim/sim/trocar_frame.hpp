// The trocar frame R at the incision point: header-only, needs Eigen only.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace rcmsim::sim {

/// Returns X_WR, the pose of the trocar frame R in the world W. The origin is the incision
/// point p_W (m); +z is the outward tissue normal n_W (towards the robot; it need not be unit,
/// it is normalised); +x is the world x-axis projected onto the tissue plane, or the projected
/// world y-axis where the world x-axis is (within 1e-6 rad) parallel to the normal; +y = z x x.
/// Throws std::invalid_argument when n_W is zero or non-finite.
inline Eigen::Isometry3d trocarFrameInWorld(const Eigen::Vector3d& p_W,
                                            const Eigen::Vector3d& n_W) {
  const double n_norm = n_W.norm();
  if (!n_W.allFinite() || !(n_norm > 1e-12)) {
    throw std::invalid_argument(
        "trocarFrameInWorld: the tissue normal must be a non-zero finite vector");
  }
  const Eigen::Vector3d z_W = n_W / n_norm;
  // project the world x-axis onto the tissue plane, falling back to the world y-axis
  Eigen::Vector3d x_W = Eigen::Vector3d::UnitX() - z_W.x() * z_W;
  if (x_W.norm() < 1e-6) x_W = Eigen::Vector3d::UnitY() - z_W.y() * z_W;
  x_W.normalize();
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  X_WR.linear().col(0) = x_W;
  X_WR.linear().col(1) = z_W.cross(x_W);
  X_WR.linear().col(2) = z_W;
  X_WR.translation() = p_W;
  return X_WR;
}

}  // namespace rcmsim::sim
