#include "rcmsim/sim/implicit_fast_step.hpp"

#include <cassert>
#include <string>

#include "rcmsim/sim/world_loader.hpp"

namespace rcmsim::sim {
namespace {

[[noreturn]] void unsupported(const std::string& what) {
  throw WorldError("physics.integrator implicitfast: " + what +
                   " is not supported (use physics.integrator: implicit)");
}

std::string actuatorName(const mjModel* m, int a) {
  const char* name = mj_id2name(m, mjOBJ_ACTUATOR, a);
  return name ? std::string(name) : "#" + std::to_string(a);
}

}  // namespace

ImplicitFastStep::ImplicitFastStep(const mjModel* m) : nv_(m->nv) {
  if (m->na != 0) unsupported("an actuator with activation state");
  if (m->ntendon != 0) unsupported("a tendon");
  if (m->opt.density != 0.0 || m->opt.viscosity != 0.0) unsupported("a fluid (density/viscosity)");
  for (int a = 0; a < m->nu; ++a) {
    const std::string who = "actuator '" + actuatorName(m, a) + "'";
    if (m->actuator_trntype[a] != mjTRN_JOINT) unsupported(who + " without a joint transmission");
    const int j = m->actuator_trnid[2 * a];
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) {
      unsupported(who + " on a ball or free joint");
    }
    if (m->actuator_dyntype[a] != mjDYN_NONE) unsupported(who + " with dynamics");
    if (m->actuator_gaintype[a] != mjGAIN_FIXED) unsupported(who + " with a non-fixed gain");
    if (m->actuator_biastype[a] != mjBIAS_NONE && m->actuator_biastype[a] != mjBIAS_AFFINE) {
      unsupported(who + " with a user bias");
    }
    // a force that grows with the velocity (biasprm[2] > 0) would make M + h B indefinite
    if (m->actuator_biastype[a] == mjBIAS_AFFINE && m->actuator_biasprm[mjNBIAS * a + 2] > 0.0) {
      unsupported(who + " with a positive velocity bias (biasprm[2] > 0)");
    }
  }
  for (int i = 0; i < m->nv; ++i) {
    if (m->dof_damping[i] < 0.0) unsupported("negative joint damping (dof " + std::to_string(i) + ")");
  }
  H_.assign(static_cast<size_t>(nv_) * nv_, 0.0);
  f_.assign(nv_, 0.0);
  qacc_.assign(nv_, 0.0);
}

void ImplicitFastStep::step2(const mjModel* m, mjData* d) {
  // mj_step2's stages up to its integrator call (MuJoCo 2.2.2)
  mj_fwdActuation(m, d);
  mj_fwdAcceleration(m, d);
  mj_fwdConstraint(m, d);
  mj_sensorAcc(m, d);
  mj_checkAcc(m, d);
  integrate(m, d);
}

void ImplicitFastStep::integrate(const mjModel* m, mjData* d) {
  assert(m->nv == nv_ && "ImplicitFastStep used with another model than its constructor's");
  const int nv = nv_;
  const mjtNum h = m->opt.timestep;
  mjtNum* H = H_.data();
  // H = M + h B, B the derivative of the damping and servo forces with respect to -qvel
  mj_fullM(m, H, d->qM);
  if (!(m->opt.disableflags & mjDSBL_PASSIVE)) {
    for (int i = 0; i < nv; ++i) H[i * nv + i] += h * m->dof_damping[i];
  }
  if (!(m->opt.disableflags & mjDSBL_ACTUATION)) {
    for (int a = 0; a < m->nu; ++a) {
      if (m->actuator_biastype[a] != mjBIAS_AFFINE) continue;
      // kept while the force is clamped at its forcerange, as MuJoCo's derivative does: the
      // true derivative is then 0, but dropping it makes the step explicit exactly when the
      // velocity error is large, and a clamped 1 ms servo then chatters around its command
      const int v = m->jnt_dofadr[m->actuator_trnid[2 * a]];
      const mjtNum gear = m->actuator_gear[6 * a];
      // force = gain ctrl + b0 + b1 length + b2 velocity, velocity = gear qvel[v]
      H[v * nv + v] -= h * gear * gear * m->actuator_biasprm[mjNBIAS * a + 2];
    }
  }
  // M is positive definite and B >= 0 (checked by the constructor): a rank below nv means a
  // degenerate inertia; report it as MuJoCo reports a bad acceleration, and do not integrate
  if (mju_cholFactor(H, nv, mjMINVAL) < nv) {
    mj_warning(d, mjWARN_BADQACC, 0);
    return;
  }
  for (int i = 0; i < nv; ++i) f_[i] = d->qfrc_smooth[i] + d->qfrc_constraint[i];
  mju_cholSolve(qacc_.data(), H, f_.data(), nv);
  // semi-implicit Euler: velocities first, positions with the new velocities
  for (int i = 0; i < nv; ++i) d->qvel[i] += h * qacc_[i];
  mj_integratePos(m, d->qpos, d->qvel, h);
  d->time += h;
  // qacc_warmstart: mj_fwdConstraint stored it already (MuJoCo 2.2.2's Euler adds nothing)
}

}  // namespace rcmsim::sim
