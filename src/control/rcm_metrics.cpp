#include "rcmsim/control/rcm_metrics.hpp"

namespace rcmsim::control {

double rcmError(const Eigen::Vector3d& p_WR, const Eigen::Vector3d& p_WT,
                const Eigen::Vector3d& a_W) {
  const Eigen::Vector3d TR = p_WR - p_WT;
  const double n = a_W.norm();
  if (!(n > 0.0) || !a_W.allFinite()) return TR.norm();
  // the component of TR orthogonal to the axis is the distance to the line
  return TR.cross(a_W / n).norm();
}

}  // namespace rcmsim::control
