#include "rcmsim/control/insertion_law.hpp"

#include "rcmsim/control/augmented_jacobian_law.hpp"
#include "rcmsim/control/task_priority_law.hpp"
#include "rcmsim/control/weighted_law.hpp"

namespace rcmsim::control {

std::unique_ptr<InsertionLaw> makeInsertionLaw(const ControllerConfig& config) {
  switch (config.method) {
    case ControlMethod::AugmentedJacobian: return std::make_unique<AugmentedJacobianLaw>();
    case ControlMethod::Weighted: return std::make_unique<WeightedLaw>();
    case ControlMethod::TaskPriority: break;
  }
  return std::make_unique<TaskPriorityLaw>();
}

double insertionDepthBlend(double tip_to_incision_m, double min_insertion_depth) {
  const double d0 = min_insertion_depth;
  const double x = d0 > 0.0 ? (tip_to_incision_m - d0) / d0 : 1.0;
  return x <= 0.0 ? 0.0 : (x >= 1.0 ? 1.0 : x * x * (3.0 - 2.0 * x));
}

Eigen::Matrix3d axialBlendMatrix(const InsertionGeometry& g) {
  const double w = insertionDepthBlend(g.tip_to_incision_m, g.config->min_insertion_depth);
  const Eigen::Vector3d a_W = g.R_EW.transpose() * g.a_E;
  Eigen::Matrix3d B = w * Eigen::Matrix3d::Identity();
  B.noalias() += (1.0 - w) * (a_W * a_W.transpose());
  return B;
}

}  // namespace rcmsim::control
