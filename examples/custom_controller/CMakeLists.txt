# A controller of your own, run through rcmsim's runner against the installed package:
#   cmake -S examples/custom_controller -B build-example -DCMAKE_PREFIX_PATH=<rcmsim prefix>
#   cmake --build build-example && build-example/custom_controller [SCENARIO.yaml] [OUT_DIR]
cmake_minimum_required(VERSION 3.22)
project(rcmsim_custom_controller LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(rcmsim 0.1 REQUIRED)
add_executable(custom_controller main.cpp)
# rcmsim::run brings the scenario loader, the MuJoCo plant and the control core with it
target_link_libraries(custom_controller PRIVATE rcmsim::run)
target_compile_definitions(custom_controller PRIVATE
  RCMSIM_INSTALLED_MODEL_DIR="${rcmsim_MODEL_DIR}"
  RCMSIM_INSTALLED_SCENARIO_DIR="${rcmsim_SCENARIO_DIR}")
