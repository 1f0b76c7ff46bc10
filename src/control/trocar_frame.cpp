#include "rcmsim/control/trocar_frame.hpp"

#include <stdexcept>

namespace rcmsim::control {

Eigen::Isometry3d trocarFrameWorld(const Eigen::Vector3d& p_WR, const Eigen::Vector3d& normal_W) {
  const double n = normal_W.norm();
  if (!normal_W.allFinite() || !(n > 0.0)) {
    throw std::invalid_argument("trocarFrameWorld: the normal must be finite and non-zero");
  }
  const Eigen::Vector3d z_W = normal_W / n;

  // x: world x projected onto the tissue plane, or world y where x is parallel to the normal
  Eigen::Vector3d x_W = Eigen::Vector3d::UnitX() - z_W.x() * z_W;
  if (x_W.norm() < kTrocarFrameParallelTolerance) {
    x_W = Eigen::Vector3d::UnitY() - z_W.y() * z_W;
  }
  x_W.normalize();
  const Eigen::Vector3d y_W = z_W.cross(x_W);

  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  X_WR.linear().col(0) = x_W;
  X_WR.linear().col(1) = y_W;
  X_WR.linear().col(2) = z_W;
  X_WR.translation() = p_WR;
  return X_WR;
}

}  // namespace rcmsim::control
