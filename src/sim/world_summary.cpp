#include "rcmsim/sim/world_summary.hpp"

#include <iomanip>
#include <sstream>

#include "rcmsim/control/trocar_frame.hpp"

namespace rcmsim::sim {
namespace {

const char* name(const mjModel* m, mjtObj type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n != nullptr ? n : "(unnamed)";
}

const char* jointType(int t) {
  switch (t) {
    case mjJNT_FREE:
      return "free";
    case mjJNT_BALL:
      return "ball";
    case mjJNT_SLIDE:
      return "slide";
    case mjJNT_HINGE:
      return "hinge";
    default:
      return "?";
  }
}

}  // namespace

std::string describeWorld(const mjModel* m, const WorldConfig& cfg) {
  std::ostringstream os;
  os << std::setprecision(6);
  os << "MuJoCo " << mj_versionString() << " world: nq=" << m->nq << " nv=" << m->nv
     << " nu=" << m->nu << " nbody=" << m->nbody << " ngeom=" << m->ngeom << " nsite=" << m->nsite
     << " ncam=" << m->ncam << " nlight=" << m->nlight << "\n";
  os << "physics: timestep " << m->opt.timestep << " s, MJCF integrator "
     << (m->opt.integrator == mjINT_IMPLICIT ? "implicit"
         : m->opt.integrator == mjINT_RK4    ? "RK4"
                                             : "Euler")
     << " (the plant steps with physics.integrator, default implicitfast), collision "
     << (m->opt.collision == mjCOL_PAIR ? "predefined pairs only"
         : m->opt.collision == mjCOL_DYNAMIC ? "dynamic only"
                                             : "all")
     << " (" << m->npair << " pairs), gravity [" << m->opt.gravity[0] << " " << m->opt.gravity[1] << " " << m->opt.gravity[2]
     << "] m/s^2\n";

  // bodies with their mass
  double total = 0.0;
  os << "bodies:";
  for (int b = 1; b < m->nbody; ++b) {
    os << " " << name(m, mjOBJ_BODY, b) << "(" << m->body_mass[b] << " kg)";
    total += m->body_mass[b];
  }
  os << "\n  total mass " << total << " kg\n";

  os << "joints:\n";
  for (int j = 0; j < m->njnt; ++j) {
    const bool linear = m->jnt_type[j] == mjJNT_SLIDE;
    os << "  " << name(m, mjOBJ_JOINT, j) << ": " << jointType(m->jnt_type[j]);
    if (m->jnt_limited[j]) {
      os << ", range [" << m->jnt_range[2 * j] << ", " << m->jnt_range[2 * j + 1] << "] "
         << (linear ? "m" : "rad");
    }
    const int v = m->jnt_dofadr[j];
    os << ", damping " << m->dof_damping[v] << (linear ? " N s/m" : " N m s/rad");
    if (m->jnt_stiffness[j] > 0)
      os << ", stiffness " << m->jnt_stiffness[j] << (linear ? " N/m" : " N m/rad");
    if (m->dof_armature[v] > 0) os << ", armature " << m->dof_armature[v] << " kg m^2";
    os << "\n";
  }

  os << "actuators (velocity servos, force = kv (ctrl - qdot)):\n";
  for (int a = 0; a < m->nu; ++a) {
    os << "  " << name(m, mjOBJ_ACTUATOR, a) << " -> "
       << name(m, mjOBJ_JOINT, m->actuator_trnid[2 * a]) << ": kv "
       << m->actuator_gainprm[mjNGAIN * a] << " N m s/rad, ctrl [" << m->actuator_ctrlrange[2 * a]
       << ", " << m->actuator_ctrlrange[2 * a + 1] << "] rad/s";
    if (m->actuator_forcelimited[a]) {
      os << ", force [" << m->actuator_forcerange[2 * a] << ", "
         << m->actuator_forcerange[2 * a + 1] << "] N m";
    }
    os << "\n";
  }

  os << "sites:";
  for (int s = 0; s < m->nsite; ++s) os << " " << name(m, mjOBJ_SITE, s);
  os << "\ncameras:";
  for (int c = 0; c < m->ncam; ++c) os << " " << name(m, mjOBJ_CAMERA, c);
  os << "\n";

  const Eigen::Isometry3d X_WR = control::trocarFrameWorld(cfg.incision_W, cfg.tissue_normal_W);
  os << "tool: length " << cfg.tool_length << " m, radius " << cfg.tool_radius
     << " m, axis = flange +z\n";
  os << "trocar: incision [" << cfg.incision_W.transpose() << "] m, normal ["
     << X_WR.linear().col(2).transpose() << "], lateral stiffness " << cfg.trocar_stiffness
     << " N/m, damping " << cfg.trocar_damping << " N s/m, normal stiffness "
     << cfg.normalStiffness() << " N/m, damping " << cfg.normalDamping() << " N s/m\n";
  os << "  ring: " << cfg.trocar_ring_segments << " capsules of radius "
     << cfg.trocar_ring_tube_radius << " m, clearance " << cfg.trocar_clearance << " m, mass "
     << cfg.trocar_mass << " kg, friction " << cfg.trocar_friction << "\n";
  os << "initial q [" << cfg.q_initial.transpose() << "] rad\n";
  return os.str();
}

}  // namespace rcmsim::sim
