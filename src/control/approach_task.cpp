#include "rcmsim/control/approach_task.hpp"

namespace rcmsim::control {

Twist ApproachTask::twist(const Eigen::Vector3d& TR_E, double gain) {
  // pure translation: the tip moves at gain * TR, no rotation
  Twist tau;
  tau.head<3>() = gain * TR_E;
  tau.tail<3>().setZero();
  return tau;
}

}  // namespace rcmsim::control
