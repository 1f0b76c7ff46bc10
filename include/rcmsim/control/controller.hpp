// The controller interface the runner drives: one control step from measured joints to a joint
// velocity command, plus what the runner needs around it (docs/controllers.md).
#pragma once

#include <Eigen/Geometry>

#include "rcmsim/control/arm_model.hpp"
#include "rcmsim/control/clearance_task.hpp"
#include "rcmsim/control/controller_config.hpp"
#include "rcmsim/control/path.hpp"
#include "rcmsim/control/rate_limiter.hpp"

namespace rcmsim::control {

/// Phase of the task controller.
enum class Phase {
  Approach,   ///< tip outside: align the tool with R and bring the tip to R
  Insertion,  ///< tip at or past R: follow the path about the pivot
  Done,       ///< the path's end was reached: hold alignment, tip velocity zero
};

/// Status of one step. Every status gives finite outputs.
enum class ControlStatus {
  Ok,                    ///< normal step
  TipAtIncision,         ///< insertion with |TR| < min_insertion_depth: axial tip motion only
  TipBesideAxis,         ///< insertion with |a.TR| < min_axial_cosine |TR|: alignment only
  MisalignmentTooLarge,  ///< angle(a, u) > max_misalignment (a.u >= 0): zero command (hold)
  ToolPointsAway,        ///< a.u < 0 (includes the unstable a = -u): zero command (hold)
  FlangeAtIncision,      ///< |ER| ~ 0: u undefined, zero command (hold)
  NonFiniteInput,        ///< q not finite: zero command
  NumericalFailure,      ///< a non-finite intermediate value: zero command
};

/// Returns a short name of the phase ("approach", "insertion", "done").
const char* toString(Phase phase);
/// Returns a short name of the status ("ok", "tip_at_incision", ...).
const char* toString(ControlStatus status);

/// Outputs of ControlStack::step(), all finite.
struct ControlStepResult {
  JointVector qd_cmd;  ///< rad/s, joint velocity command (one per joint, set by step())
  Twist twist_E{Twist::Zero()};                 ///< [m/s; rad/s], flange twist in the flange frame
  Phase phase{Phase::Approach};                 ///< phase after this step's switching logic
  ControlStatus status{ControlStatus::Ok};      ///< see ControlStatus
  double e1_norm{0.0};                          ///< 1, |a x u|
  double rcm_error_m{0.0};                      ///< m, distance from p_WR to the tool axis line
  double path_error_m{0.0};                     ///< m, |d| of the windowed projection (approach: |TR|)
  double path_progress{0.0};                    ///< 1, in [0, 1], never decreasing
  double tip_to_incision_m{0.0};                ///< m, |TR|
  double velocity_scale{1.0};                   ///< 1, uniform joint-velocity scale applied
  double damping{0.0};                          ///< DLS damping mu used
  double speed_scale{1.0};                      ///< 1, sigma: time scale of the secondary task
                                                ///< (approach: of the whole twist); 1 in Report
  bool limited{false};                          ///< the safety net changed the command
  Eigen::Vector3d p_WT{Eigen::Vector3d::Zero()};  ///< m, tool tip in the world
  Eigen::Vector3d a_W{Eigen::Vector3d::UnitZ()};  ///< 1, unit tool axis in the world
  Eigen::Vector3d v_t_W{Eigen::Vector3d::Zero()};  ///< m/s, tip velocity asked of the insertion
};

/// One step of a controlled stop through the safety net `limiter`: the command of `dof` joints
/// towards zero within the limits (twist, tip velocity and speed scale zero; out.limited set).
/// Returns true while the command is not yet zero. Controllers' brake() use it.
bool brakeStep(RateLimiter& limiter, int dof, ControlStepResult& out);

/// A controller a run::Simulation can drive. ControlStack implements it for the shipped
/// methods, CommandedController for commands from outside; a user's controller may implement it
/// directly (examples/custom_controller). Per control step the simulation calls
/// setIncisionEstimate() (when the scenario tracks the incision), step(), then pathDistance()
/// and incisionPoint() for the metrics; after a watchdog abort, brake() until it returns false
/// (in enforce mode). step() is on the real-time path: it must not allocate or throw, and must
/// give finite outputs for any finite input.
class Controller {
 public:
  virtual ~Controller() = default;
  /// A short name of the method, e.g. "task_priority" (metrics.json, compare tables).
  virtual const char* name() const = 0;
  /// Back to the approach phase at the path start.
  virtual void reset() = 0;
  /// One control step from the measured joint positions q (rad).
  virtual void step(const JointVector& q, ControlStepResult& out) = 0;
  /// Brings the command to rest within the command limits; returns true while it is not zero.
  virtual bool brake(ControlStepResult& out) = 0;
  /// True while a phase switch is still being smoothed (the runner waits before it ends a run).
  virtual bool settling() const { return false; }
  /// The incision point is estimated at p_WR (m, world), moving at v_WR (m/s, world).
  virtual void setIncisionEstimate(const Eigen::Vector3d& p_WR, const Eigen::Vector3d& v_WR) = 0;
  /// The arm's clearance to the patient and table as measured before this step (scenarios with
  /// a patient; docs/patient.md). A controller without a clearance task ignores it.
  virtual void setClearance(const ClearanceReading& reading) { (void)reading; }
  /// The servos' lag as the robot's model gives it before this step (dynamic plant): S = Kv^-1 M,
  /// with M the arm's joint-space inertia and Kv the servos' gains, so that a velocity servo
  /// follows qd_d(t) when commanded qd_d + S qdd_d. A controller without a lead ignores it.
  virtual void setServoLag(const JointMatrix& S) { (void)S; }
  /// The incision point the controller targets now (m, world).
  virtual const Eigen::Vector3d& incisionPoint() const = 0;
  /// The nominal incision point it was built with (m, world).
  virtual const Eigen::Vector3d& nominalIncisionPoint() const = 0;
  /// The distance (m) from p_W, in the path's nominal frame, to the path, without side effects.
  virtual double pathDistance(const Eigen::Vector3d& p_W) const = 0;
  /// The reference path (m, world, nominal incision).
  virtual const Path& path() const = 0;
  /// The configuration: the runner reads period, limit_mode and limits from it.
  virtual const ControllerConfig& config() const = 0;
};

}  // namespace rcmsim::control
