// The per-step entry point: FK, task controller (alignment, approach/insertion, path) and mapping.
#pragma once

#include <Eigen/Geometry>

#include <memory>

#include "rcmsim/control/alignment_task.hpp"
#include "rcmsim/control/arm_model.hpp"
#include "rcmsim/control/controller.hpp"
#include "rcmsim/control/controller_config.hpp"
#include "rcmsim/control/insertion_law.hpp"
#include "rcmsim/control/corner_plan.hpp"
#include "rcmsim/control/joint_mapping.hpp"
#include "rcmsim/control/kinematics.hpp"
#include "rcmsim/control/path.hpp"
#include "rcmsim/control/path_follower.hpp"
#include "rcmsim/control/rate_limiter.hpp"
#include "rcmsim/control/speed_scaling.hpp"

namespace rcmsim::control {

/// Task-priority RCM controller (Dahroug et al.) plus joint mapping, for a 7-DOF arm holding a
/// straight tool. Per step, with E the flange frame, T the tip, R the (nominal, fixed) incision
/// point and a the tool axis in E:
///   tau  = tau1 + N tau2,   tau1 = -lambda L^+ e1   (AlignmentTask, first priority)
///   tau2 = ApproachTask (Approach: tip to R, plus a rotation about R that turns the tool onto
///          the path's first segment when entry_alignment_gain > 0) | InsertionTask(v_t)
///          (Insertion) | 0 (Done)
///   v_t  = PathFollower (alpha K_s + beta d), rotated into E
///   qd   = JointMapping(J_E, tau, q)
/// The phase switches Approach -> Insertion when |TR| < approach_tolerance, and Insertion ->
/// Done at the path's end. Guards (see ControlStatus) never produce NaN.
/// With config.limit_mode = Enforce (docs/command-limits.md) the command respects the joint
/// velocity, acceleration and jerk limits at every step, from rest: the secondary task is
/// time-scaled by sigma (SpeedScaling) so that qd = f + sigma g stays within the limits, the
/// path's vertices and end are planned ahead (CornerPlan), the approach's tip and angular speeds
/// are capped and ramped from rest, and a per-joint RateLimiter is the safety net that catches
/// what is left (holds, guards, the feedback's own jumps); out.limited counts its interventions.
/// At a phase switch the part of the last command that the new phase leaves out fades out at the
/// limits (settling() is true meanwhile), so that neither the approach's end nor the path's end
/// is a step of the command.
/// The alignment task (f) is never scaled for the sake of the secondary task. The path must start at
/// the incision point and enter along the tool axis (the tip cannot move sideways at the pivot).
/// step() allocates nothing.
/// The insertion law (tau1 + N T v_t above) is an InsertionLaw: config.method picks a shipped one
/// (docs/controllers.md); a user's law can be passed in instead. The approach, the phases, the
/// limits and the joint mapping are the same for every law, and the stack never asks which law
/// it holds: the law's returnGain() and hasReportTwist() say what differs, so a law built by
/// hand gives the run of the method that ships it.
class ControlStack final : public Controller {
 public:
  /// Builds the stack; validates arm, tool and config (throws std::invalid_argument). `law`
  /// null: the shipped law of config.method.
  ControlStack(const ArmModel& arm, const ToolModel& tool, Path path,
               const Eigen::Vector3d& p_WR, const ControllerConfig& config,
               std::unique_ptr<InsertionLaw> law = nullptr);
  ControlStack(const ControlStack&) = delete;
  ControlStack& operator=(const ControlStack&) = delete;

  /// The insertion law's name.
  const char* name() const override { return law_->name(); }
  /// Returns to the approach phase at the path start.
  void reset() override;

  /// Runs one control step from the measured joint positions q (rad) and fills `out`.
  void step(const JointVector& q, ControlStepResult& out) override;

  /// Returns the current phase.
  Phase phase() const { return state_.phase; }
  /// Returns the incision point the controller targets (m, world): the nominal one, or the last
  /// estimate given to setIncisionEstimate().
  const Eigen::Vector3d& incisionPoint() const override { return state_.p_WR; }
  /// Returns the nominal incision point given at construction (m, world).
  const Eigen::Vector3d& nominalIncisionPoint() const override { return p_WR_nominal_; }
  /// Moves the controller's incision point to the estimate p_WR (m, world), moving at v_WR
  /// (m/s, world), from the next step on (docs/disturbances.md). Everything tied to the incision
  /// moves with it: the alignment's pivot, the approach's goal and the path, which is rigid with
  /// the incision (translated by p_WR minus the nominal point). v_WR is fed forward as a
  /// translation of the whole tool, [R_EW v_WR; 0], so that a moving incision is followed
  /// without lag; that feed-forward is never time-scaled for the path. A non-finite estimate is
  /// ignored (the last one stays). reset() returns to the nominal point at rest.
  void setIncisionEstimate(const Eigen::Vector3d& p_WR, const Eigen::Vector3d& v_WR) override;
  void setServoLag(const JointMatrix& S) override;
  /// The servo lead's low-pass, in control periods (its time constant).
  static constexpr double kServoLeadFilterPeriods = 2.0;
  /// The largest alpha in [0, 1] for which plan + alpha lead keeps each joint's acceleration and
  /// jerk, from the last command v_prev and its acceleration a_prev, within `fraction` of the
  /// limits. When no alpha does: alpha_prev (at most 1), or -1 for a negative alpha_prev.
  static double leadScale(const JointVector& plan, const JointVector& lead, const JointVector& v_prev,
                          const JointVector& a_prev, const CommandLimits& limits, double dt,
                          double fraction, double alpha_prev);
  /// The limits the servo lead keeps within (what the plan's limit_margin leaves).
  static CommandLimits leadLimits(const ControllerConfig& c);
  /// The clearance measured before the next step: the clearance task (ClearanceTask, below the
  /// RCM and path tasks, in their redundancy; enforce mode) acts on it while the part is nearer
  /// than config.clearance_distance. reset() forgets it.
  void setClearance(const ClearanceReading& reading) override { clearance_ = reading; }
  /// The windowed distance (m) from p_W, a point in the path's nominal frame (the tip minus the
  /// incision's offset from nominal), to the path, without moving the follower.
  double pathDistance(const Eigen::Vector3d& p_W) const override;
  /// Returns the path.
  const Path& path() const override { return path_; }
  /// Returns the configuration.
  const ControllerConfig& config() const override { return config_; }
  /// Returns the arm model.
  const ArmModel& arm() const { return arm_; }
  /// Returns the tool model.
  const ToolModel& tool() const { return tool_; }
  /// Brings the command to rest within the limits (a controlled stop after the run ended or
  /// aborted): qd_cmd is the safety net's output towards zero; phase and geometry are not
  /// updated. Returns true while the command is not yet zero.
  bool brake(ControlStepResult& out) override;
  /// True while a phase switch's last motion is still being faded out (Enforce).
  bool settling() const override { return state_.start_handover || handover_scale_.sigma() > 0.0; }
  /// Returns the alignment data of the last step (flange frame).
  const AlignmentTaskData& alignment() const { return align_; }
  /// The insertion law.
  const InsertionLaw& law() const { return *law_; }

 /// Everything a step changes that is not inside a component with its own reset() (the path
  /// follower, the safety net, the speed scalings, the corner plan, the law): reset() re-assigns
  /// the whole struct, so a reset stack is a new one.
  struct State {
    Phase phase{Phase::Approach};
    Eigen::Vector3d p_WR{Eigen::Vector3d::Zero()};      ///< m, world: the incision targeted
    Eigen::Vector3d v_WR{Eigen::Vector3d::Zero()};      ///< m/s, world: the estimate's velocity
    Eigen::Vector3d offset_W{Eigen::Vector3d::Zero()};  ///< m, p_WR - nominal (the path's shift)
    bool start_handover{false};  ///< a phase switch happened: fade the last command out
    JointVector handover;        ///< rad/s, what the switch left out of the last command
    PathFollowerOutput path_out{};  ///< the follower's last step
    InsertionLawOutput law_out{};   ///< the law's last step
    JointVector plan_prev;          ///< rad/s, the last command before the servo lead
    JointVector plan_acc;           ///< rad/s^2, its finite-difference acceleration
    bool has_plan_prev{false};
    double lead_scale{1.0};         ///< 1, the lead's share kept last step (leadScale)
  };
  /// The stack's state (tests compare a reset stack with a fresh one).
  const State& state() const { return state_; }

 private:
  // what the second task asks for this step, and how the command is to be made of it
  struct SecondTask {
    Twist tau2{Twist::Zero()};  // approach twist (the report law's input)
    bool insertion_twist{false};  // tau = tau_f + T_W v_t
    bool report_twist{false};     // report mode: the law's own reportTwist()
    bool tip_moves{false};        // report twist: v_t_E is the tip velocity (else at rest)
    bool use_law{false};          // the law's compute() gives tau_f and T_W
    bool feed_forward{false};     // a moving incision estimate
    Eigen::Vector3d v_t_E{Eigen::Vector3d::Zero()};      // m/s, flange frame (report twist)
    Eigen::Vector3d v_fixed_W{Eigen::Vector3d::Zero()};  // m/s, beta d, not time-scaled
    Eigen::Vector3d v_dir_W{Eigen::Vector3d::Zero()};    // m/s, alpha K, time-scaled by sigma
    Twist ff_E{Twist::Zero()};                            // the incision's feed-forward
    Eigen::Matrix<double, 6, 3> NT{Eigen::Matrix<double, 6, 3>::Zero()};  // tip -> twist
    InsertionStatus ins{InsertionStatus::Ok};
    ControlStatus status{ControlStatus::Ok};  // enforce mode's status
  };
  static ControlStatus statusOf(InsertionStatus ins);
  // FK, the geometry in E, the errors, the guards and the alignment task; false: held
  bool measure(const JointVector& q, ControlStepResult& out);
  // the phase logic and the second task
  SecondTask secondTask(ControlStepResult& out);
  // report mode: the twist, then the joint mapping
  void commandReport(const JointVector& q, SecondTask& task, ControlStepResult& out);
  // enforce mode: f, g and sigma, then the safety net
  void commandEnforced(const JointVector& q, SecondTask& task, ControlStepResult& out);
  void approachTerms(const SecondTask& task, JointVector& f, JointVector& g,
                     ControlStepResult& out);
  // returns the speed target of the vertices ahead
  double insertionTerms(SecondTask& task, JointVector& f, JointVector& g, ControlStepResult& out);
  void hold(ControlStatus status, ControlStepResult& out);
  // enforce mode: sigma target from the vertices and the end ahead of the projection
  double cornerTarget(const PathProjection& pr, const JointVector& g, double& w_next);
  // enforce mode: sigma for qd = f + sigma g, the command, the safety net
  void commandScaled(const JointVector& f_task, const JointVector& g, double target,
                     ControlStepResult& out);
  void limitedTwist(ControlStepResult& out) const;
  ScaleRateBounds secondaryRateBounds(const JointVector& g) const;
  bool enforce() const { return config_.limit_mode == LimitMode::Enforce; }

  ArmModel arm_;
  ToolModel tool_;
  Path path_;
  Eigen::Vector3d p_WR_nominal_;
  Eigen::Vector3d entry_W_;  // unit direction of the path's first segment
  ControllerConfig config_;
  std::unique_ptr<InsertionLaw> law_;
  double beta_path_{0.0};  // 1/s, the follower's return-to-path gain (law_->returnGain())
  State initial_{};
  State state_{};
  PathFollower follower_;
  RateLimiter limiter_;
  RateLimiter lead_limiter_;  // the servo lead, within the limits' share the plan leaves
  SpeedScaling scaling_{};
  SpeedScaling handover_scale_{};  // fades the last approach command's secondary part out
  CornerPlan corner_;
  ClearanceTask clearance_task_;
  ClearanceReading clearance_{};
  // workspace: written before it is read in every step
  InsertionGeometry geometry_{};
  JointMappingSettings mapping_;
  KinematicsData kin_{};
  ArmJacobian J_E_;  // 6 x dof
  AlignmentTaskData align_{};
  DampedInverse inverse_{};
  JointByTip M_W_;  // world tip velocity -> joint velocity through the insertion task, N and J#
  JointMatrix servo_lag_;      // s, S = Kv^-1 M from setServoLag()
  bool has_servo_lag_{false};
  JointVector lead_;           // rad/s, S qdd of the plan this step
};

}  // namespace rcmsim::control
