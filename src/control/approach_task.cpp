#include "rcmsim/control/approach_task.hpp"

namespace rcmsim::control {

Twist ApproachTask::twist(const Eigen::Vector3d& TR_E, double gain) {
  // pure translation: the tip moves at gain * TR, no rotation
  Twist tau;
  tau.head<3>() = gain * TR_E;
  tau.tail<3>().setZero();
  return tau;
}

Twist ApproachTask::entryAlignmentTwist(const Eigen::Vector3d& a_E, const Eigen::Vector3d& d_E,
                                        const Eigen::Vector3d& ER_E, double gain) {
  // rotate about R: the flange origin moves as a point at -ER from the pivot
  Twist tau;
  const Eigen::Vector3d w = gain * a_E.cross(d_E);
  tau.tail<3>() = w;
  tau.head<3>() = -w.cross(ER_E);
  return tau;
}

}  // namespace rcmsim::control
