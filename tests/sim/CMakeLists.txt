# tests for rcmsim_sim (MuJoCo world, loader, plant); each binary is fast (< a few s)
rcmsim_test(world_config_test world_config_test.cpp LIBS rcmsim::sim rcmsim::description)
rcmsim_test(world_loader_test world_loader_test.cpp LIBS rcmsim::sim rcmsim::description)
rcmsim_test(warnings_test warnings_test.cpp LIBS rcmsim::sim rcmsim::description)
rcmsim_test(world_summary_test world_summary_test.cpp LIBS rcmsim::sim rcmsim::description)
rcmsim_test(kinematics_crosscheck_test kinematics_crosscheck_test.cpp
            LIBS rcmsim::sim rcmsim::description rcmsim::control)
# the generated arm against MuJoCo's own URDF compile of the same file
rcmsim_test(urdf_native_crosscheck_test urdf_native_crosscheck_test.cpp
            LIBS rcmsim::sim rcmsim::description rcmsim::control)
rcmsim_test(dynamic_plant_test dynamic_plant_test.cpp LIBS rcmsim::sim rcmsim::description)
# replaces the global operator new to count allocations: kept in its own binary
# (normal builds only: the sanitizers own operator new)
if(NOT RCMSIM_SANITIZE)
  rcmsim_test(dynamic_plant_alloc_test dynamic_plant_alloc_test.cpp LIBS rcmsim::sim rcmsim::description)
endif()
rcmsim_test(implicit_fast_step_test implicit_fast_step_test.cpp LIBS rcmsim::sim rcmsim::description)
