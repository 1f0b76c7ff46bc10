// Time scaling of the secondary task: a scale factor sigma in [0, 1] with bounded rate and
// bounded second derivative, chosen from the joint limits.
#pragma once

#include "rcmsim/control/command_limits.hpp"

namespace rcmsim::control {

/// Bounds on the scale's rate for a command qd = f + sigma g (f: the part that is not scaled,
/// g: the scaled part at sigma = 1, both rad/s).
struct ScaleRateBounds {
  double rate{0.0};   ///< 1/s, largest |dsigma/dt|: g dsigma/dt within margin * acceleration
  double accel{0.0};  ///< 1/s^2, largest |d2sigma/dt2|: g d2sigma/dt2 within margin * jerk
};

/// Returns the bounds for the scaled part g, with margin in (0, 1] of the limits (infinite
/// where g is zero).
ScaleRateBounds scaleRateBounds(const JointVector& g, const CommandLimits& limits, double margin);

/// The interval [lo, hi] of sigma for which f + sigma g keeps margin * (velocity, acceleration,
/// jerk) against the previous command qd_prev and its acceleration a_prev over one period dt.
/// Returns false (and the interval of the velocity and acceleration bounds alone, or of the
/// velocity bound alone) when no sigma meets all three.
bool scaleInterval(const JointVector& f, const JointVector& g, const JointVector& qd_prev,
                   const JointVector& a_prev, const CommandLimits& limits, double dt, double margin,
                   double& lo, double& hi);

/// A scale sigma in [0, 1] that follows a target with |dsigma/dt| <= rate and
/// |d2sigma/dt2| <= accel (a second-order, time-optimal tracker): sigma moves at the largest
/// rate from which it can still stop at the target, so that the scaled joint velocities change
/// with bounded acceleration and jerk. Starts at rest at sigma = 0. No allocation.
class SpeedScaling {
 public:
  /// Back to sigma = 0 at rest.
  void reset() {
    sigma_ = 0.0;
    rate_ = 0.0;
  }
  /// Advances one period dt (s) towards target (clamped to [0, 1]) and returns sigma.
  double update(double target, const ScaleRateBounds& bounds, double dt);
  /// Sets sigma (clamped to [0, 1]) at rest.
  void hold(double sigma) {
    sigma_ = sigma < 0.0 ? 0.0 : (sigma > 1.0 ? 1.0 : sigma);
    rate_ = 0.0;
  }
  /// Overrides the state when a later stage had to change sigma (rate from the change).
  void override(double sigma, double dt);
  /// The scale and its rate (1/s).
  double sigma() const { return sigma_; }
  double rate() const { return rate_; }

 private:
  double sigma_{0.0};
  double rate_{0.0};
};

}  // namespace rcmsim::control
