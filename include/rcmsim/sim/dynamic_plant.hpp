// The MuJoCo plant: velocity-servoed arm with gravity compensation, tool and compliant trocar.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "rcmsim/control/arm_model.hpp"
#include "rcmsim/sim/implicit_fast_step.hpp"
#include "rcmsim/sim/integrator.hpp"
#include "rcmsim/sim/mujoco_ptr.hpp"
#include "rcmsim/sim/trocar_motion.hpp"
#include "rcmsim/sim/world_layout.hpp"

namespace rcmsim::sim {

/// Result of one control period of DynamicPlant::step(); the per-step path reports through this
/// status instead of throwing.
enum class StepStatus {
  kOk,         ///< the state is finite and MuJoCo raised no warning
  kWarning,    ///< MuJoCo raised a warning (see DynamicPlant::firstWarning())
  kNonFinite,  ///< qpos or qvel holds NaN or Inf (the run must stop)
};

/// Dynamic plant on the rcmsim world (see docs/world-model.md).
///
/// Control law per control period T (an integer multiple N of the model's timestep h):
///  - ctrl_i = clamp(qd_cmd_i, ctrlrange_i) for the velocity servo of joint i, which applies
///    tau_i = kv_i (ctrl_i - qdot_i) (N m, forcerange-limited) through MuJoCo;
///  - then N times: mj_step1() (positions, velocities, qfrc_bias = C(q, qdot) qdot + g(q) by
///    mj_rne), qfrc_applied = qfrc_bias on the arm's 7 dofs and on the 3 trocar dofs (the trocar
///    weight is carried by the tissue, so its springs rest at the nominal incision point), then
///    mj_step2()'s stages (actuation, constraints) and the integrator: ImplicitFastStep for
///    Integrator::kImplicitFast (the default), MuJoCo's implicit integrator (mj_step2) for
///    Integrator::kImplicit. This cancels gravity and
///    Coriolis/centrifugal forces of the arm (with the tool) exactly at the start of each
///    physics step; contact forces are not compensated.
///  - A physics step that starts with the tool shaft touching a ring capsule, or within the
///    world's `trocar_contact_lookahead` of one (a contact in the pairs' gap), is split into
///    `contact_substeps` equal steps of h / contact_substeps. At 1 ms a shaft wedged in the
///    ring is not resolved: its two contacts take turns, the peak ring force comes out 5 times
///    the converged one and the shaft's play 1.8 times (a softer contact does not cure it;
///    docs/world-model.md has the convergence study). Steps without contact are unchanged, and
///    the clock advances by exactly h either way.
///
/// Preconditions: the model comes from loadWorld() (names of WorldLayout present); T/h is an
/// integer within 1e-9 (validated). The plant shares the model read-only (many plants, e.g.
/// threads of a sweep, may share one) and owns its mjData. step() and all readouts allocate
/// nothing. Units: m, rad, s, N.
class DynamicPlant {
 public:
  /// Creates the plant on `model` with control period `control_period` (s), integrated by
  /// `integrator`, and resets it; throws std::invalid_argument for a bad period, WorldError for
  /// a model without the world's named elements or one the integrator does not support.
  DynamicPlant(MjModelShared model, double control_period,
               Integrator integrator = Integrator::kImplicitFast,
               int contact_substeps = kDefaultContactSubsteps);

  /// Physics steps per physics step in contact with the ring (1: no split). At the default
  /// 1 ms timestep, 2 leaves the peak ring force at most 3 times the converged one and the RCM
  /// error to the trocar centre within 40 %, both from above; 8 converges them, at about half
  /// the speed of a run that touches the ring a quarter of the time (docs/world-model.md).
  static constexpr int kDefaultContactSubsteps = 2;
  /// The largest contact_substeps the constructor takes.
  static constexpr int kMaxContactSubsteps = 64;

  /// Resets to the model's "initial" keyframe (arm at the configured initial angles, trocar at
  /// rest, zero velocities, time 0) and clears the warning counters.
  void reset();
  /// Resets like reset() but with the arm at joint angles q (rad).
  void reset(const control::JointVector& q);
  /// Number of arm joints of the model.
  int dof() const { return layout_.dof; }

  /// Moves the trocar mount's anchor by `motion` from now on (breathing). The anchor enters as
  /// the springs' moving rest point: on each trocar slide i the physics step adds
  /// k_i a_i(t) + c_i da_i/dt(t) to the applied force, so the spring and damper pull towards
  /// the moving anchor, and the tissue plate (a mocap body) is moved with it. An inactive
  /// motion (zero amplitude, the default) changes nothing.
  void setTrocarMotion(const TrocarMotion& motion) { motion_ = motion; }
  /// Returns the anchor's motion.
  const TrocarMotion& trocarMotion() const { return motion_; }

  /// Advances one control period with commanded joint velocities qd_cmd (rad/s, clamped to the
  /// actuators' ctrlrange) and returns the state check after the last physics step.
  StepStatus step(const control::JointVector& qd_cmd);

  /// Applies the wrench f_W (force N, then torque N m, world frame, at the body's centre of
  /// mass: MuJoCo's xfrc_applied) to body `body` in every physics step from now on, and removes
  /// any other body's; a zero wrench removes it. std::invalid_argument for a body id out of
  /// range (the world body 0 included) or a non-finite wrench. reset() removes it.
  void setBodyWrench(int body, const Eigen::Matrix<double, 6, 1>& f_W);
  /// The trocar's joints: trocar_x, trocar_y, trocar_z (m, from rest in the trocar frame),
  /// trocar_tilt_x, trocar_tilt_y (rad).
  std::array<double, 5> trocarJoints() const;

  /// The servos' lag at the state of the last physics step: S = Kv^-1 M (s), M the arm's
  /// joint-space inertia (armature included; kg m^2), Kv the velocity servos' gains (N m s/rad):
  /// the servos follow qd_d(t) when commanded qd_d + S qdd_d. Allocates nothing.
  void servoLag(control::JointMatrix& S) const;
  /// Returns the arm joint angles (rad).
  control::JointVector q() const;
  /// Returns the arm joint velocities (rad/s).
  control::JointVector qd() const;
  /// Returns the flange pose in the world, X_WF, from site "flange".
  Eigen::Isometry3d X_WF() const;
  /// Returns the tool tip position in the world, p_WT (m), from site "tool_tip".
  Eigen::Vector3d p_WT() const;
  /// Returns the unit tool axis in the world (the flange +z axis).
  Eigen::Vector3d toolAxisWorld() const;
  /// Returns the trocar ring displacement from its rest position, in the world frame (m): from
  /// the moving anchor when the mount moves (the springs' stretch).
  Eigen::Vector3d trocarDisplacementWorld() const;
  /// Returns the norm of trocarDisplacementWorld() (m).
  double trocarDisplacement() const { return trocarDisplacementWorld().norm(); }
  /// Returns the point where the incision is at the current time (m, world): the nominal
  /// incision point moved with the mount's anchor (fixed without a trocar motion).
  Eigen::Vector3d p_WIncisionNow() const;
  /// Returns the current trocar centre in the world (m) from the trocar's slide coordinates (no
  /// pose update: the same point as site "trocar", to rounding).
  Eigen::Vector3d trocarCentreWorld() const;
  /// Returns the current trocar centre in the world (m), from site "trocar".
  Eigen::Vector3d p_WTrocar() const;
  /// Returns the incision point in the world (m), from site "incision" on the tissue plate (it
  /// moves with the anchor; the nominal point without a trocar motion).
  Eigen::Vector3d p_WIncision() const;
  /// Returns the total force the tool shaft exerts on the trocar ring, in the world frame (N):
  /// the sum over tool/ring contacts of normal plus friction forces (mj_contactForce), averaged
  /// over the physics steps of the last control period, each weighted by its length (what a
  /// force sensor sampled at the control rate behind an anti-aliasing filter reads); after a
  /// reset, the force at the reset state.
  Eigen::Vector3d trocarContactForceWorld() const { return f_ring_W_; }
  /// Returns the norm of trocarContactForceWorld() (N).
  double trocarContactForce() const { return trocarContactForceWorld().norm(); }
  /// Returns the number of active tool/ring contacts.
  int trocarContactCount() const;
  /// Returns the first MuJoCo warning since the last reset (one line) or an empty string.
  std::string firstWarning() const;
  /// Returns true when qpos and qvel are all finite.
  bool stateFinite() const;
  /// Returns the simulation time (s).
  double time() const { return data_->time; }
  /// Returns the number of physics steps per control period.
  int substeps() const { return substeps_; }
  /// Returns the number of steps a physics step in contact with the ring is split into.
  int contactSubsteps() const { return contact_substeps_; }
  /// Returns the control period (s).
  double controlPeriod() const { return control_period_; }
  /// Returns the integrator that advances the plant.
  Integrator integrator() const { return integrator_; }

  /// Returns the shared model.
  const mjModel* model() const { return model_.get(); }
  /// Returns the plant's mjData with its poses (xpos, site_xpos, ...) brought up to the
  /// integrated state, for rendering or tests; writing to it bypasses the plant.
  mjData* data() {
    ensurePoses();
    return data_.get();
  }
  /// Returns the plant's mjData, read-only.
  const mjData* data() const {
    ensurePoses();
    return data_.get();
  }
  /// Returns the resolved element indices.
  const WorldLayout& layout() const { return layout_; }

 private:
  /// Runs mj_kinematics when the poses lag the integrated state (after step()).
  void ensurePoses() const;
  /// One physics step of the model `m` (the shared one, or fine_model_): bias compensation,
  /// the moving anchor, the integrator.
  void physicsStep(const mjModel* m);
  /// The force on the ring at the last physics step (N, world).
  Eigen::Vector3d ringForceNow() const;
  /// True when the last physics step found the shaft touching a ring capsule or in a pair's gap.
  bool ringContactNear() const;

  MjModelShared model_;
  MjDataPtr data_;
  mutable bool poses_stale_{false};
  WorldLayout layout_;
  std::vector<int> arm_index_;  // per dof: its arm joint, or -1 (servoLag)
  std::vector<double> kv_;      // per arm joint: its servo's kv (servoLag)
  double control_period_{0.0};
  int substeps_{1};
  int contact_substeps_{1};
  // the shared model with opt.timestep = h / contact_substeps_, for the steps in contact: a
  // shallow copy (its arrays are the shared model's, read-only; model_ keeps them alive)
  mjModel fine_model_{};
  Eigen::Vector3d f_ring_W_{Eigen::Vector3d::Zero()};  // N, the ring force over the last period
  Integrator integrator_{Integrator::kImplicitFast};
  std::optional<ImplicitFastStep> implicit_fast_;  // set for Integrator::kImplicitFast
  TrocarMotion motion_{};
  Eigen::Vector3d p_WR0_{Eigen::Vector3d::Zero()};       // the anchor's rest point (tissue body)
  Eigen::Matrix3d R_WR_{Eigen::Matrix3d::Identity()};    // trocar frame in the world
  std::array<double, 3> k_trocar_{}, c_trocar_{};        // slide stiffness (N/m), damping (N s/m)
};

}  // namespace rcmsim::sim
