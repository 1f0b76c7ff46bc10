// rcmsim's velocity-implicit integration step for MuJoCo 2.2.2 (MuJoCo 3's "implicitfast").
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

namespace rcmsim::sim {

/// Integrates one physics step implicitly in the velocity-dependent forces whose derivative is
/// diagonal and cheap: joint damping and the actuators' velocity feedback (a <velocity kv>
/// servo's force kv (ctrl - qdot)). With h the timestep, M the joint-space inertia (armature
/// included), B = diag(dof_damping) + sum_a gear_a^2 kv_a e_j e_j^T over the actuators (also
/// while a force is clamped at its forcerange, as in MuJoCo's own derivative), it solves
///
///     (M + h B) qacc = qfrc_smooth + qfrc_constraint
///
/// by a sparse L^T D L factorisation along the kinematic tree (qM's layout, as mj_factorM
/// does for M) and advances qvel += h qacc, qpos by mj_integratePos with
/// the new qvel, time += h (semi-implicit Euler). The constraint solver's warm start is what
/// mj_fwdConstraint saved, as with MuJoCo 2.2.2's Euler.
///
/// This is MuJoCo 2.2.2's `implicit` integrator without the derivative of the RNE (Coriolis and
/// centrifugal) forces: the scheme of MuJoCo >= 2.3.3's `implicitfast`, which 2.2.2 does not
/// have. Like 2.2.2's derivative it keeps a servo's kv while the force is clamped (some newer
/// MuJoCo versions drop it). With passive forces enabled it matches MuJoCo's Euler integrator
/// to rounding when all velocity feedback is joint damping (tested; under mjDSBL_PASSIVE it
/// leaves the damping out of the operator, where 2.2.2's Euler keeps it), and it keeps the
/// stiff 1 ms velocity servos stable where the explicit terms of Euler do not. A pivot at or below
/// mjMINVAL raises mjWARN_BADQACC and skips the integration.
///
/// Preconditions of the model (checked by the constructor, which throws WorldError): no
/// activation states (na = 0), every actuator a joint transmission with no dynamics, a fixed
/// gain and an affine or no bias whose velocity term is <= 0; joint damping >= 0; no tendons;
/// no fluid forces (density and viscosity 0). step2() and integrate() must get the model given
/// to the constructor, and allocate nothing.
class ImplicitFastStep {
 public:
  /// Checks the model and allocates the step's buffers; throws WorldError naming the first
  /// unsupported element.
  explicit ImplicitFastStep(const mjModel* m);

  /// Runs mj_step2's stages (actuation, acceleration, constraints, acceleration sensors, state
  /// check) and then the velocity-implicit integration, in place of mj_step2(). `d` must have
  /// been through mj_step1() (or mj_forward's position and velocity stages) at this state.
  void step2(const mjModel* m, mjData* d);

  /// Only the integration (after the forward dynamics have filled qM, qfrc_smooth,
  /// qfrc_constraint, actuator_force at this state).
  void integrate(const mjModel* m, mjData* d);

 private:
  int nv_{0};
  std::vector<mjtNum> H_;     // nM, M + h B in qM's sparse layout, then its L^T D L factor
  std::vector<mjtNum> qacc_;  // nv, right-hand side, then the implicit acceleration
};

}  // namespace rcmsim::sim
