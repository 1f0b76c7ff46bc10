// The controller's estimate of a breathing incision point: a tracker with a model of the breath.
#pragma once

#include <Eigen/Core>

namespace rcmsim::control {

/// From one reading z_k of the incision point per control period T (m, world), estimates its
/// position and velocity with an observer whose model holds the breath. Per axis the reading is
///   z = p + c1,
/// with p a drift at constant velocity v (what the breath does not explain), and c1 the breath:
/// the first coordinate of a doubled oscillator at the breathing rate w,
///   d/dt psi1 = j w psi1 + psi2,   d/dt psi2 = j w psi2,   psi1 = c1 + j s1,  psi2 = c2 + j s2,
/// so that (a + b t) e^(j w t) is part of the model: a sinusoid at w of any amplitude and phase,
/// and, to first order, one whose rate is off w. The state x = [p, v, c1, s1, c2, s2] moves
/// with F = exp(A T) per period, and the observer
///   x^- = F x,   x = x^- + L (z - H x^-),   H = [1, 0, 1, 0, 0, 0],
/// places the six poles of its error, (I - L H) F, at exp(-T / tau) (Ackermann's formula at
/// construction, in the basis (F - I)^k / T^k, which keeps it well conditioned at 1 kHz).
///
/// It follows breathing at w, and a drift at constant velocity, with no steady lag however long
/// tau is, while the reading's noise passes only up to about 1 / tau: a long tau averages the
/// tracker's noise out of the pivot and out of the velocity fed forward, which a polynomial
/// tracker (IncisionEstimator) cannot do without lagging the breath by (w tau)^3 of its
/// amplitude. A breath at a rate off w by dw is followed with an error of about (dw tau)^2 of
/// its amplitude (the doubled oscillator; a single one would leave |dw| tau); a drift whose
/// velocity changes lags by about its acceleration times tau^2.
///
/// The first reading is taken as it is, at rest, with no breath. The breath it does not yet know
/// would take a long tau many seconds to learn, so the observer warms up: it starts with a time
/// constant of kWarmupStart (or tau if shorter) and doubles it each time the run has lasted
/// kWarmupFactor of the current one, up to tau (the gains of each stage are computed at
/// construction). Preconditions (checked): T > 0, tau >= 4 T, 0 < w T < pi / 2. Eigen only,
/// no allocation.
class PeriodicIncisionEstimator {
 public:
  static constexpr int kStates = 6;
  static constexpr double kWarmupStart = 0.3;  // s, the first stage's time constant
  static constexpr double kWarmupFactor = 8.0;  // a stage lasts until t = 8 times the next's tau
  static constexpr int kMaxStages = 10;
  using State = Eigen::Matrix<double, kStates, 1>;
  using Transition = Eigen::Matrix<double, kStates, kStates>;

  /// period T (s), time constant tau (s), breathing rate (Hz); throws std::invalid_argument.
  PeriodicIncisionEstimator(double period, double time_constant, double rate_hz);

  /// Forgets every reading.
  void reset();
  /// Takes the reading of this control period.
  void update(const Eigen::Vector3d& z_W);

  /// m, world: the estimated position p + c1 (zero before the first reading).
  const Eigen::Vector3d& position() const { return p_W_; }
  /// m/s, world: the estimated velocity v + d/dt c1 = v - w s1 + c2 (zero at first).
  const Eigen::Vector3d& velocity() const { return v_W_; }
  /// m, world: the breath's part of the position, c1.
  Eigen::Vector3d breath() const { return x_.row(2).transpose(); }
  /// The observer gain L at time constant tau, after the warm-up (the same for every axis).
  const State& gain() const { return gains_[stages_ - 1]; }
  /// The time constant in use now (s).
  double timeConstant() const { return taus_[stage_]; }
  /// The gain of the error's poles exp(-T / tau) for time constant tau: Ackermann's formula.
  static State observerGain(const Transition& f, double period, double time_constant,
                            double omega);
  /// The state transition F over one period.
  const Transition& transition() const { return f_; }

 private:
  double period_;
  double omega_;  // rad/s
  Transition f_;
  State gains_[kMaxStages];
  double taus_[kMaxStages];
  int stages_{1};
  int stage_{0};
  long long updates_{0};
  bool started_{false};
  Eigen::Matrix<double, kStates, 3> x_{Eigen::Matrix<double, kStates, 3>::Zero()};  // per axis
  Eigen::Vector3d p_W_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d v_W_{Eigen::Vector3d::Zero()};
};

}  // namespace rcmsim::control
