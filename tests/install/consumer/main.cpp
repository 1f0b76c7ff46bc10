// Uses the installed rcmsim: kinematics from rcmsim::control, the MuJoCo world from rcmsim::sim.
#include <cstdio>
#include <exception>

#include "rcmsim/control/kinematics.hpp"
#include "rcmsim/sim/dynamic_plant.hpp"
#include "rcmsim/sim/world_loader.hpp"

int main() {
  try {
    rcmsim::sim::WorldConfig cfg;
    rcmsim::sim::DynamicPlant plant(
        rcmsim::sim::MjModelShared(
            rcmsim::sim::loadWorld(std::string(RCMSIM_INSTALLED_MODEL_DIR) + "/world.xml.in", cfg)),
        0.002);
    for (int k = 0; k < 10; ++k) {
      if (plant.step(rcmsim::control::JointVector::Zero()) != rcmsim::sim::StepStatus::kOk) {
        std::fprintf(stderr, "step %d failed: %s\n", k, plant.firstWarning().c_str());
        return 1;
      }
    }
    rcmsim::control::ToolModel tool;
    std::printf("rcmsim consumer: tool tip at %.4f %.4f %.4f m after %.3f s\n", plant.p_WT().x(),
                plant.p_WT().y(), plant.p_WT().z(), plant.time());
    return tool.length > 0.0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rcmsim consumer: %s\n", e.what());
    return 1;
  }
}
