#include <iostream>

#include "rcmsim/description/urdf_loader.hpp"

int main(int argc, char** argv) {
  try {
    const std::string path = argc > 1 ? argv[1] : RCMSIM_MODEL_DIR "/arm.urdf";
    const auto model = rcmsim::description::loadArmModelFromUrdf(path);
    std::cout << "arm: " << rcmsim::control::kArmDof << " joints\n";
  } catch (const std::exception& e) {
    std::cerr << "rcmsim: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
