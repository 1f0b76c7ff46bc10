#include "rcmsim/control/periodic_incision_estimator.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace rcmsim::control {

PeriodicIncisionEstimator::PeriodicIncisionEstimator(double period, double time_constant,
                                                     double rate_hz) {
  if (!std::isfinite(period) || !(period > 0.0)) {
    throw std::invalid_argument("PeriodicIncisionEstimator: period must be > 0 s");
  }
  if (!std::isfinite(time_constant) || !(time_constant >= 4.0 * period)) {
    throw std::invalid_argument("PeriodicIncisionEstimator: time constant must be >= 4 periods");
  }
  period_ = period;
  omega_ = 2.0 * M_PI * rate_hz;
  const double theta = omega_ * period;
  if (!std::isfinite(theta) || !(theta > 0.0) || !(theta < 0.5 * M_PI)) {
    throw std::invalid_argument(
        "PeriodicIncisionEstimator: the breathing rate must be > 0 Hz and below a quarter of "
        "the control rate");
  }
  const double T = period;
  // F = exp(A T): the drift [[1, T], [0, 1]]; the doubled oscillator [[Rot, T Rot], [0, Rot]]
  Eigen::Matrix2d rot;
  rot << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  f_.setIdentity();
  f_(0, 1) = T;
  f_.block<2, 2>(2, 2) = rot;
  f_.block<2, 2>(2, 4) = T * rot;
  f_.block<2, 2>(4, 4) = rot;
  // the warm-up: time constants tau / 2^i down to kWarmupStart
  int n = 1;
  while (n < kMaxStages && time_constant / std::pow(2.0, n) >= kWarmupStart - 1e-12 &&
         time_constant / std::pow(2.0, n) >= 4.0 * period) {
    ++n;
  }
  stages_ = n;
  for (int i = 0; i < n; ++i) {
    taus_[i] = time_constant / std::pow(2.0, n - 1 - i);
    gains_[i] = observerGain(f_, period, taus_[i], omega_);
  }
}

PeriodicIncisionEstimator::State PeriodicIncisionEstimator::observerGain(const Transition& f,
                                                                         double period,
                                                                         double time_constant,
                                                                         double omega) {
  const double T = period;
  const double theta = omega * period;
  // G = F - I, with cos(theta) - 1 = -2 sin^2(theta / 2) so that its small entries are exact
  Transition g = f - Transition::Identity();
  const double cm1 = -2.0 * std::sin(0.5 * theta) * std::sin(0.5 * theta);
  for (int i = 2; i < kStates; ++i) g(i, i) = cm1;
  // The error of the filter form evolves with (I - L H) F = F - L C, C = H F. Ackermann's
  // formula, every pole at lambda: L = phi(F) O^-1 e_6, phi(F) = (F - lambda I)^6, O the
  // observability matrix of (F, C). Its rows C F^k are nearly equal at a small T; the rows
  // C G^k / T^k span the same space (a unit triangular change of basis, which leaves O^-1 e_6
  // as it is up to the factor T^5) and are well conditioned.
  Eigen::Matrix<double, 1, kStates> h = Eigen::Matrix<double, 1, kStates>::Zero();
  h(0) = 1.0;
  h(2) = 1.0;
  Transition obs;
  Eigen::Matrix<double, 1, kStates> row = h * f;
  for (int i = 0; i < kStates; ++i) {
    obs.row(i) = row;
    row = row * g / T;
  }
  const double mu = -std::expm1(-T / time_constant);  // 1 - lambda
  const Transition shifted = g + mu * Transition::Identity();
  const Transition sq = shifted * shifted;
  const Transition phi = sq * sq * sq;
  const State last = obs.fullPivLu().solve(State::Unit(kStates - 1));
  const State gain = phi * last / std::pow(T, kStates - 1);
  if (!gain.allFinite()) {
    throw std::invalid_argument("PeriodicIncisionEstimator: no finite observer gain");
  }
  return gain;
}

void PeriodicIncisionEstimator::reset() {
  started_ = false;
  stage_ = 0;
  updates_ = 0;
  x_.setZero();
  p_W_.setZero();
  v_W_.setZero();
}

void PeriodicIncisionEstimator::update(const Eigen::Vector3d& z_W) {
  if (!started_) {
    started_ = true;
    x_.setZero();
    x_.row(0) = z_W.transpose();
  } else {
    ++updates_;
    if (stage_ + 1 < stages_ &&
        static_cast<double>(updates_) * period_ >= kWarmupFactor * taus_[stage_ + 1]) {
      ++stage_;
    }
    const Eigen::Matrix<double, kStates, 3> pred = f_ * x_;
    const Eigen::RowVector3d r = z_W.transpose() - pred.row(0) - pred.row(2);
    x_ = pred + gains_[stage_] * r;
  }
  p_W_ = (x_.row(0) + x_.row(2)).transpose();
  v_W_ = (x_.row(1) - omega_ * x_.row(3) + x_.row(4)).transpose();
}

}  // namespace rcmsim::control
