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
  H_.assign(static_cast<size_t>(m->nM), 0.0);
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
  const int* madr = m->dof_Madr;
  const int* parent = m->dof_parentid;
  mjtNum* H = H_.data();
  // H = M + h B in MuJoCo's sparse layout of qM (row i: M(i,i), then M(i,j) for the ancestors
  // j of dof i, nearest first); B is diagonal: joint damping and the servos' kv
  mju_copy(H, d->qM, m->nM);
  if (!(m->opt.disableflags & mjDSBL_PASSIVE)) {
    for (int i = 0; i < nv; ++i) H[madr[i]] += h * m->dof_damping[i];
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
      H[madr[v]] -= h * gear * gear * m->actuator_biasprm[mjNBIAS * a + 2];
    }
  }
  // H = L^T D L along the kinematic tree (the factorisation mj_factorM applies to qM): for
  // k from the leaves up, eliminate M(k,i) for every ancestor i of k. Row k's entries from
  // M(k,i) on are the ancestors of i, in the same order as row i's own entries.
  for (int k = nv - 1; k >= 0; --k) {
    const int kk = madr[k];
    // M is positive definite and B >= 0 (checked by the constructor): a pivot this small
    // means a degenerate inertia; report it as MuJoCo reports a bad acceleration
    if (!(H[kk] > mjMINVAL)) {
      mj_warning(d, mjWARN_BADQACC, 0);
      return;
    }
    int ki = kk + 1;
    for (int i = parent[k]; i >= 0; i = parent[i], ++ki) {
      const mjtNum l = H[ki] / H[kk];
      const int row_i = madr[i];
      const int n_i = (i + 1 < nv ? madr[i + 1] : m->nM) - row_i;
      for (int j = 0; j < n_i; ++j) H[row_i + j] -= l * H[ki + j];
      H[ki] = l;
    }
  }
  // qacc = (L^T D L)^-1 (qfrc_smooth + qfrc_constraint)
  mjtNum* x = qacc_.data();
  for (int i = 0; i < nv; ++i) x[i] = d->qfrc_smooth[i] + d->qfrc_constraint[i];
  for (int i = nv - 1; i >= 0; --i) {  // x = L^-T x
    int adr = madr[i] + 1;
    for (int j = parent[i]; j >= 0; j = parent[j]) x[j] -= H[adr++] * x[i];
  }
  for (int i = 0; i < nv; ++i) x[i] /= H[madr[i]];  // x = D^-1 x
  for (int i = 0; i < nv; ++i) {  // x = L^-1 x
    int adr = madr[i] + 1;
    for (int j = parent[i]; j >= 0; j = parent[j]) x[i] -= H[adr++] * x[j];
  }
  // semi-implicit Euler: velocities first, positions with the new velocities
  for (int i = 0; i < nv; ++i) d->qvel[i] += h * x[i];
  mj_integratePos(m, d->qpos, d->qvel, h);
  d->time += h;
  // qacc_warmstart: mj_fwdConstraint stored it already (MuJoCo 2.2.2's Euler adds nothing)
}

}  // namespace rcmsim::sim
