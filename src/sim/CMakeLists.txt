# the MuJoCo world and plant: MuJoCo + the control core's types (no urdfdom, yaml-cpp or OSMesa)

# (the Debian mujoco include-directory fix is applied once, in cmake/rcmsimMujocoFix.cmake)

rcmsim_library(NAME sim
  SOURCES mujoco_ptr.cpp world_config.cpp world_loader.cpp warnings.cpp world_layout.cpp
          dynamic_plant.cpp world_summary.cpp implicit_fast_step.cpp
          clearance_monitor.cpp
  PUBLIC_LIBS rcmsim::control mujoco::mujoco)
