// The clearance task: keeps the arm part nearest the patient or table away from it, in the
// redundancy the RCM and path tasks leave (docs/patient.md).
#pragma once

#include <Eigen/Geometry>

#include <limits>

#include "rcmsim/control/arm_model.hpp"
#include "rcmsim/control/command_limits.hpp"
#include "rcmsim/control/joint_mapping.hpp"
#include "rcmsim/control/kinematics.hpp"
#include "rcmsim/control/rate_limiter.hpp"

namespace rcmsim::control {

/// The nearest pair of arm and obstacle, as the world measured it before this step.
struct ClearanceReading {
  bool valid{false};  ///< false: nothing measured (no patient), the task rests
  double distance_m{std::numeric_limits<double>::infinity()};  ///< m, signed
  int moved_by{0};  ///< the part moves with joints 1..moved_by (0: the welded base)
  Eigen::Vector3d p_W{Eigen::Vector3d::Zero()};  ///< m, world: the part's nearest point
  Eigen::Vector3d n_W{Eigen::Vector3d::UnitZ()};  ///< 1, world: unit, from the obstacle to it
};

/// The task, with d the distance, D = control.clearance.distance, k = control.clearance.gain:
/// while d < D the part is to move away at d_dot >= k (D - d) (at most kMaxSpeed). With r the
/// row n^T J_p (J_p the part point's Jacobian) and the command without the task qd_main, the
/// shortfall delta = k (D - d) - r qd_main, when positive, is made up within
///   span(B),  B = [I - J# J,  J# t_roll]:
/// the self-motion of the flange (nothing of the tool moves) and the tool's roll about its own
/// axis (t_roll = [0; a_E]: the axis line, the RCM and the tip stay where they are). So the task
/// never trades away the RCM or the path: it is below them, in their null space. The least-norm
/// solution is qd = (P r^T + b (r b)) delta / (r P r^T + (r b)^2), P = I - J# J, b = J# t_roll;
/// it goes to the command through two first-order low-passes of time constant kTau (a convex
/// combination of the directions asked, uniformly scaled first so that each joint asks at most
/// `share` of min(V, A kTau / 2, J kTau^2 / 4)): its acceleration stays under share A and its
/// jerk under share J, so that the term alone is admissible and leaves the rest of the limits
/// to the other tasks. A per-joint rate limiter would not do: clipping joints one by one turns
/// the term out of the null space, and the shaft slides at the incision. The filtered term is
/// projected back onto this step's span(B). step() allocates nothing.
class ClearanceTask {
 public:
  /// The largest approach speed it asks for (m/s).
  static constexpr double kMaxSpeed = 0.05;
  /// s, the time constant of each of its two low-passes.
  static constexpr double kTau = 0.05;
  /// `limits`: the arm's; `share` in (0, 1]: the fraction of them the term may use.
  ClearanceTask(const CommandLimits& limits, double period, double share = 0.25);
  /// Back to rest.
  void reset();
  /// The term qd_c (rad/s) to add to the command this step. `inverse` is the step's factored
  /// J_E (its self-motion and J#), `kin` the forward kinematics of the same q, `axis_F` the tool
  /// axis in the flange frame (through the flange origin).
  void step(const ArmModel& arm, const KinematicsData& kin, const ArmJacobian& J_E,
            const DampedInverse& inverse, const Eigen::Vector3d& axis_F, const ClearanceReading& r,
            double distance, double gain, const JointVector& qd_main, JointVector& qd_c);
  /// The last term (rad/s).
  const JointVector& last() const { return out_; }
  /// m/s: the speed away from the obstacle the task asked of the part at the last step (0: at rest).
  double lastShortfall() const { return shortfall_; }

 private:
  JointVector bound_;   // rad/s, per joint: the most the term asks of it
  double period_;
  JointVector desired_, x1_, out_;
  double shortfall_{0.0};
};

/// Scales the velocity, acceleration and jerk limits by `share`.
CommandLimits scaledLimits(const CommandLimits& limits, double share);

}  // namespace rcmsim::control
