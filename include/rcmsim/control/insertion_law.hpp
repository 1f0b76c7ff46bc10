// The plug-in point of the controller: how the insertion phase turns the RCM error and the tip
// velocity the path asks for into a flange twist (docs/controllers.md).
#pragma once

#include <Eigen/Geometry>
#include <memory>

#include "rcmsim/control/alignment_task.hpp"
#include "rcmsim/control/arm_model.hpp"
#include "rcmsim/control/controller_config.hpp"
#include "rcmsim/control/insertion_task.hpp"

namespace rcmsim::control {

/// What an insertion law sees at one step, all in the flange frame E unless named otherwise.
/// The tool axis passes through the flange origin E; R is the incision point the controller
/// targets; T is the tip.
struct InsertionGeometry {
  Eigen::Matrix3d R_EW{Eigen::Matrix3d::Identity()};  ///< rotation world -> E
  Eigen::Vector3d ER_E{Eigen::Vector3d::Zero()};      ///< m, flange origin to R
  Eigen::Vector3d ET_E{Eigen::Vector3d::Zero()};      ///< m, flange origin to the tip
  Eigen::Vector3d TR_E{Eigen::Vector3d::Zero()};      ///< m, tip to R
  Eigen::Vector3d a_E{Eigen::Vector3d::UnitZ()};      ///< 1, unit tool axis
  double tip_to_incision_m{0.0};                      ///< m, |TR|
  /// the alignment task of this step (e1, L, N, tau1 = -lambda L^+ e1); always computed
  const AlignmentTaskData* alignment{nullptr};
  const ControllerConfig* config{nullptr};            ///< gains and thresholds
  /// false in the Done phase, where only tau_f is used: a law may skip the tip map then
  bool need_tip_map{true};
};

/// A law's answer: the flange twist is tau_E = tau_f + T_W v_t_W for the world tip velocity
/// v_t_W (m/s) that the path follower asks for. It must be linear in v_t_W, because the command
/// limits time-scale the path's tangential part of v_t_W (docs/command-limits.md).
struct InsertionLawOutput {
  Twist tau_f{Twist::Zero()};  ///< [m/s; rad/s], the part without tip motion (the RCM's own)
  Eigen::Matrix<double, 6, 3> T_W{Eigen::Matrix<double, 6, 3>::Zero()};  ///< world tip
                                                                        ///< velocity -> twist
  InsertionStatus status{InsertionStatus::Ok};  ///< reported as the step's ControlStatus
};

/// The interface a controller of the insertion phase implements. ControlStack owns one and calls
/// it in the insertion and done phases; everything around it (approach, phases, path follower,
/// incision estimate, command limits, joint mapping with its self-motion) is shared, so that two
/// laws differ only in the law. Implementations must not allocate in compute() or advance().
class InsertionLaw {
 public:
  virtual ~InsertionLaw() = default;
  /// A short name, e.g. "task_priority" (metrics.json, compare tables).
  virtual const char* name() const = 0;
  /// Back to the state before any insertion (ControlStack::reset()).
  virtual void reset() {}
  /// Called once, at the step where the approach ends, before the first compute().
  virtual void start(const InsertionGeometry& /*geometry*/) {}
  /// Fills `out` for this step.
  virtual void compute(const InsertionGeometry& geometry, InsertionLawOutput& out) = 0;
  /// Called after the step's command is final, with the world tip velocity v_t_W (m/s) it was
  /// made for, the uniform velocity scale the joint mapping applied, and the period (s): a law
  /// with internal state (the augmented Jacobian's lambda) integrates it here.
  virtual void advance(const Eigen::Vector3d& /*v_t_W*/, double /*scale*/, double /*dt*/) {}
  /// 1/s, the path follower's return-to-path gain beta (v_t = alpha K + beta d) that this law
  /// asks for, from the configuration it runs with: config.beta unless the law has its own.
  virtual double returnGain(const ControllerConfig& config) const { return config.beta; }
  /// True when, in report mode (no command limits), the law gives its whole flange twist itself
  /// through reportTwist() instead of tau_f + T_W v_t: the form of a law that is not linear in
  /// v_t, such as the paper's eq (34) with its unblended insertion task.
  virtual bool hasReportTwist() const { return false; }
  /// Report mode, when hasReportTwist(): the flange twist tau_E for the tip velocity v_t_E (m/s,
  /// flange frame; null in the done phase, where the tip does not move) and the step's status.
  virtual void reportTwist(const InsertionGeometry& /*geometry*/, const Eigen::Vector3d* /*v_t_E*/,
                           Twist& tau_E, InsertionStatus& status) {
    tau_E.setZero();
    status = InsertionStatus::NonFinite;
  }
};

/// Returns the shipped law that config.method names.
std::unique_ptr<InsertionLaw> makeInsertionLaw(const ControllerConfig& config);

/// The weight w in [0, 1] of the full tip velocity against its axial part near the incision:
/// 0 at |TR| <= min_insertion_depth d0, 1 at |TR| >= 2 d0, smoothstep between (1 when d0 = 0).
/// Within d0 of the pivot the tip cannot move sideways without moving the shaft at R.
double insertionDepthBlend(double tip_to_incision_m, double min_insertion_depth);

/// Returns B (world) such that v -> B v keeps the axial part of a tip velocity and weights its
/// lateral part by insertionDepthBlend(): B = w I + (1 - w) a a^T, a the tool axis in the world.
Eigen::Matrix3d axialBlendMatrix(const InsertionGeometry& geometry);

}  // namespace rcmsim::control
