// Error metrics of an RCM task: distance of the incision point to the tool's axis line.
#pragma once

#include <Eigen/Geometry>

namespace rcmsim::control {

/// Returns the distance (m) from the incision point p_WR to the infinite line through the tool
/// tip p_WT with direction a_W (the shaft axis), all in the world frame. a_W need not be unit but
/// must be non-zero; a zero or non-finite a_W returns |p_WR - p_WT|.
double rcmError(const Eigen::Vector3d& p_WR, const Eigen::Vector3d& p_WT,
                const Eigen::Vector3d& a_W);

}  // namespace rcmsim::control
