// The controller's estimate of a moving incision point from periodic position readings.
#pragma once

#include <Eigen/Core>

namespace rcmsim::control {

/// From one reading z_k of the incision point per control period T (m, world; a tracked trocar),
/// estimates its position and velocity with a second-order tracking (alpha-beta) filter:
///   p_pred = p + T v,   r = z_k - p_pred,   p = p_pred + a r,   v = v + (b / T) r,
///   a = 2 T / tau,   b = (T / tau)^2,
/// the discrete form of a critically damped tracker of natural frequency 1/tau. It follows a
/// point moving at constant velocity without lag (a constant acceleration A with a lag of
/// A tau^2), and passes the reading's noise only up to about 1/tau: the controller's pivot and
/// the velocity fed forward do not jump with each noisy reading.
///
/// Order::ConstantAcceleration adds the acceleration to the state (an alpha-beta-gamma
/// tracker, three poles at -1/tau):
///   p_pred = p + T v + T^2/2 c,  v_pred = v + T c,
///   p = p_pred + (3 T / tau) r,  v = v_pred + (3 T / tau^2) r,  c = c + (T / tau^3) r.
/// It follows a constant acceleration without lag, and a sinusoid of angular frequency w with
/// an error of about (w tau)^3 of its amplitude: breathing is followed, not lagged.
///
/// The first reading is taken as it is, at rest. Preconditions (checked): T > 0, tau >= 2 T
/// (second order), tau >= 4 T (third order). Eigen only, no allocation.
class IncisionEstimator {
 public:
  enum class Order { ConstantVelocity, ConstantAcceleration };
  /// period T (s), time constant tau (s) and the motion model; throws std::invalid_argument.
  IncisionEstimator(double period, double time_constant, Order order = Order::ConstantVelocity);

  /// Forgets every reading.
  void reset();
  /// Takes the reading of this control period.
  void update(const Eigen::Vector3d& z_W);

  /// m, world: the estimated position (zero before the first reading).
  const Eigen::Vector3d& position() const { return p_W_; }
  /// m/s, world: the estimated velocity (zero before the second reading).
  const Eigen::Vector3d& velocity() const { return v_W_; }
  /// m/s^2, world: the estimated acceleration (zero for Order::ConstantVelocity).
  const Eigen::Vector3d& acceleration() const { return c_W_; }

 private:
  double period_;
  double a_;  // position gain 2 T / tau
  double b_;  // velocity gain (T / tau)^2 (times T: the change of v per unit residual)
  double g_{0.0};  // acceleration gain T / tau^3 (1/s^2), third order only
  bool started_{false};
  Eigen::Vector3d p_W_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d v_W_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d c_W_{Eigen::Vector3d::Zero()};
};

}  // namespace rcmsim::control
