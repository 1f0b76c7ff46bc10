#include "rcmsim/control/incision_estimator.hpp"

#include <cmath>
#include <stdexcept>

namespace rcmsim::control {

IncisionEstimator::IncisionEstimator(double period, double time_constant, Order order)
    : period_(period) {
  if (!std::isfinite(period) || !(period > 0.0)) {
    throw std::invalid_argument("IncisionEstimator: period must be > 0 s");
  }
  if (!std::isfinite(time_constant) || !(time_constant >= 2.0 * period)) {
    throw std::invalid_argument("IncisionEstimator: time constant must be >= 2 periods");
  }
  const double x = period / time_constant;
  if (order == Order::ConstantAcceleration) {
    if (!(time_constant >= 4.0 * period)) {
      throw std::invalid_argument(
          "IncisionEstimator: time constant must be >= 4 periods for the third-order tracker");
    }
    a_ = 3.0 * x;
    b_ = 3.0 * x * x;
    g_ = x / (time_constant * time_constant);
  } else {
    a_ = 2.0 * x;
    b_ = x * x;
  }
}

void IncisionEstimator::reset() {
  started_ = false;
  p_W_.setZero();
  v_W_.setZero();
  c_W_.setZero();
}

void IncisionEstimator::update(const Eigen::Vector3d& z_W) {
  if (!started_) {
    started_ = true;
    p_W_ = z_W;
    v_W_.setZero();
    return;
  }
  if (g_ == 0.0) {
    const Eigen::Vector3d p_pred = p_W_ + period_ * v_W_;
    const Eigen::Vector3d r = z_W - p_pred;
    p_W_ = p_pred + a_ * r;
    v_W_ += (b_ / period_) * r;
    return;
  }
  const Eigen::Vector3d p_pred = p_W_ + period_ * v_W_ + (0.5 * period_ * period_) * c_W_;
  const Eigen::Vector3d r = z_W - p_pred;
  p_W_ = p_pred + a_ * r;
  v_W_ += period_ * c_W_ + (b_ / period_) * r;
  c_W_ += g_ * r;
}

}  // namespace rcmsim::control
