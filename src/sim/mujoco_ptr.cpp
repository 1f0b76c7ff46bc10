#include "rcmsim/sim/mujoco_ptr.hpp"

#include "rcmsim/sim/world_loader.hpp"

namespace rcmsim::sim {

MjDataPtr makeData(const mjModel* m) {
  if (m == nullptr) throw WorldError("makeData: model is null");
  installMujocoHandlers();
  MjDataPtr d(mj_makeData(m));
  if (!d) throw WorldError("makeData: mj_makeData failed (out of memory?)");
  return d;
}

}  // namespace rcmsim::sim
