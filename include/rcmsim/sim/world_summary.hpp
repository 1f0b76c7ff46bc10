// Human-readable description of a compiled world.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "rcmsim/sim/world_config.hpp"

namespace rcmsim::sim {

/// Returns a multi-line summary of the world: counts, bodies, joints (ranges, stiffness,
/// damping), actuators (kv, ctrl and force ranges), sites, cameras, the tool and the trocar
/// parameters of `cfg`, and the physics options, in SI units.
std::string describeWorld(const mjModel* m, const WorldConfig& cfg);

}  // namespace rcmsim::sim
