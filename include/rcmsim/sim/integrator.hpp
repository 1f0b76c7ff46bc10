// Which time integrator advances the dynamic plant.
#pragma once

namespace rcmsim::sim {

/// The dynamic plant's time integrator (scenario key `physics.integrator`, docs/world-model.md).
enum class Integrator {
  /// rcmsim's velocity-implicit step (ImplicitFastStep): implicit in the joint damping and the
  /// velocity servos' kv, explicit in the Coriolis/centrifugal forces, which the arm's drive
  /// cancels anyway (qfrc_applied = qfrc_bias). The scheme of MuJoCo >= 2.3.3's
  /// `implicitfast`, which MuJoCo 2.2.2 lacks. The default.
  kImplicitFast,
  /// MuJoCo 2.2.2's own `implicit` integrator (mj_step2): also differentiates the RNE forces,
  /// about 2.4x the cost per step of a default run (BM_PhysicsStep_Bare*).
  kImplicit,
};

}  // namespace rcmsim::sim
