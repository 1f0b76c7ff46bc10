// Indices of the named elements of the rcmsim world in a compiled mjModel.
#pragma once

#include <mujoco/mujoco.h>

#include <array>

#include "rcmsim/control/arm_model.hpp"

namespace rcmsim::sim {

/// Where the arm, tool and trocar live in mjModel/mjData arrays. Resolved once by name.
struct WorldLayout {
  int dof{0};                                       ///< number of arm joints (6 or 7)
  std::array<int, control::kMaxArmDof> arm_qpos{};  ///< qpos addresses of the arm joints
  std::array<int, control::kMaxArmDof> arm_dof{};   ///< dof (qvel) addresses of the arm joints
  std::array<int, control::kMaxArmDof> arm_act{};   ///< servo actuator ids, act1..actN
  std::array<int, control::kMaxArmDof> arm_joint{};  ///< joint ids, base to tip
  std::array<int, 3> trocar_qpos{};              ///< qpos addresses of trocar_x, trocar_y, trocar_z
  std::array<int, 3> trocar_dof{};               ///< dof addresses of trocar_x, trocar_y, trocar_z
  std::array<int, 2> trocar_tilt_qpos{};         ///< qpos addresses of trocar_tilt_x, trocar_tilt_y
  int flange_site{-1};                           ///< site "flange"
  int tool_tip_site{-1};                         ///< site "tool_tip"
  int trocar_site{-1};                           ///< site "trocar" (moves with the ring)
  int incision_site{-1};                         ///< site "incision" (fixed in the world)
  int trocar_body{-1};                           ///< body "trocar"
  int tissue_body{-1};                           ///< body "tissue" (the anchor's rest pose)
  int tissue_mocap{-1};                          ///< its mocap index, or -1 when not a mocap body
  int tool_geom{-1};                             ///< geom "tool_shaft"
  int ring_geom_begin{-1};                       ///< first ring geom id ("trocar_ring_0")
  int ring_geom_end{-1};                         ///< one past the last ring geom id
  int initial_key{-1};                           ///< keyframe "initial", or -1 when absent

  /// True when geom id g is one of the trocar ring geoms.
  bool isRingGeom(int g) const { return g >= ring_geom_begin && g < ring_geom_end; }
};

/// Looks up every element of WorldLayout by name; throws WorldError naming the first missing
/// element (the ring geoms must be contiguous, named trocar_ring_0 .. trocar_ring_<n-1>).
WorldLayout resolveWorldLayout(const mjModel* m);

}  // namespace rcmsim::sim
