#include "rcmsim/sim/world_layout.hpp"

#include <string>

#include "rcmsim/sim/world_loader.hpp"

namespace rcmsim::sim {
namespace {

int require(const mjModel* m, mjtObj type, const std::string& name, const char* kind) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    throw WorldError(std::string("world model: no ") + kind + " named '" + name + "'");
  }
  return id;
}

}  // namespace

WorldLayout resolveWorldLayout(const mjModel* m) {
  if (m == nullptr) throw WorldError("world model: model is null");
  WorldLayout L;
  // the arm's joints are those of its servos act1..actN, base to tip
  L.dof = 0;
  for (int i = 0; i < control::kMaxArmDof; ++i) {
    const std::string act = "act" + std::to_string(i + 1);
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, act.c_str());
    if (a < 0) break;
    if (m->actuator_trntype[a] != mjTRN_JOINT) throw WorldError("world model: " + act + " does not drive a joint");
    const int j = m->actuator_trnid[2 * a];
    if (m->jnt_type[j] != mjJNT_HINGE) throw WorldError("world model: the joint of " + act + " is not a hinge");
    L.arm_qpos[i] = m->jnt_qposadr[j];
    L.arm_dof[i] = m->jnt_dofadr[j];
    L.arm_act[i] = a;
    L.arm_joint[i] = j;
    ++L.dof;
  }
  if (L.dof < control::kMinArmDof) {
    throw WorldError("world model: " + std::to_string(L.dof) + " arm servos (act1..actN), expected " +
                     std::to_string(control::kMinArmDof) + " to " + std::to_string(control::kMaxArmDof));
  }
  const char* trocar_joints[3] = {"trocar_x", "trocar_y", "trocar_z"};
  for (int i = 0; i < 3; ++i) {
    const int j = require(m, mjOBJ_JOINT, trocar_joints[i], "joint");
    if (m->jnt_type[j] != mjJNT_SLIDE) {
      throw WorldError(std::string("world model: ") + trocar_joints[i] + " is not a slide joint");
    }
    L.trocar_qpos[i] = m->jnt_qposadr[j];
    L.trocar_dof[i] = m->jnt_dofadr[j];
  }
  const char* tilt_joints[2] = {"trocar_tilt_x", "trocar_tilt_y"};
  for (int i = 0; i < 2; ++i) {
    const int j = require(m, mjOBJ_JOINT, tilt_joints[i], "joint");
    if (m->jnt_type[j] != mjJNT_HINGE) {
      throw WorldError(std::string("world model: ") + tilt_joints[i] + " is not a hinge joint");
    }
    L.trocar_tilt_qpos[i] = m->jnt_qposadr[j];
  }
  L.flange_site = require(m, mjOBJ_SITE, "flange", "site");
  L.tool_tip_site = require(m, mjOBJ_SITE, "tool_tip", "site");
  L.trocar_site = require(m, mjOBJ_SITE, "trocar", "site");
  L.incision_site = require(m, mjOBJ_SITE, "incision", "site");
  L.trocar_body = require(m, mjOBJ_BODY, "trocar", "body");
  L.tissue_body = require(m, mjOBJ_BODY, "tissue", "body");
  L.tissue_mocap = m->body_mocapid[L.tissue_body];
  L.tool_geom = require(m, mjOBJ_GEOM, "tool_shaft", "geom");
  // ring geoms: trocar_ring_0 .. trocar_ring_<n-1>, contiguous ids
  L.ring_geom_begin = require(m, mjOBJ_GEOM, "trocar_ring_0", "geom");
  int n = 1;
  for (;; ++n) {
    const int g = mj_name2id(m, mjOBJ_GEOM, ("trocar_ring_" + std::to_string(n)).c_str());
    if (g < 0) break;
    if (g != L.ring_geom_begin + n)
      throw WorldError("world model: trocar ring geoms are not contiguous");
  }
  L.ring_geom_end = L.ring_geom_begin + n;
  L.initial_key = mj_name2id(m, mjOBJ_KEY, "initial");
  return L;
}

}  // namespace rcmsim::sim
