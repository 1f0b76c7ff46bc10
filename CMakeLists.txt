cmake_minimum_required(VERSION 3.22)
project(rcmsim VERSION 0.1.0 LANGUAGES C CXX)

# options are prefixed so that a parent project can set them without clashes
option(RCMSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RCMSIM_BUILD_BENCH "Build the Google Benchmark suite (rcmsim_bench)" ON)
option(RCMSIM_WERROR "Treat compiler warnings as errors" OFF)
set(RCMSIM_SANITIZE "" CACHE STRING
    "Sanitizers for every target, e.g. address,undefined (empty: none); any report aborts")
option(RCMSIM_FUZZ "Build the libFuzzer targets (needs clang; ctest -L fuzz runs them)" OFF)

# the Python package (python/, docs/python.md): on by default where Debian's pybind11-dev and
# python3-numpy are installed (tools/install-deps.sh), for the system python3 (not a pyenv or
# venv one earlier on PATH: Debian's numpy is the system python's); off in a sanitizer build,
# which python3 cannot load
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the python3 the package is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 2.6 CONFIG QUIET)
set(rcmsim_python_default OFF)
if(pybind11_FOUND AND Python3_FOUND AND NOT RCMSIM_SANITIZE AND NOT RCMSIM_FUZZ)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy"
                  RESULT_VARIABLE rcmsim_numpy_missing OUTPUT_QUIET ERROR_QUIET)
  if(rcmsim_numpy_missing EQUAL 0)
    set(rcmsim_python_default ON)
  endif()
endif()
option(RCMSIM_PYTHON "Build the Python package rcmsim (needs pybind11-dev, python3-numpy)"
       ${rcmsim_python_default})

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# fuzzing: coverage instrumentation in every library, so that libFuzzer sees into the parsers
if(RCMSIM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# sanitizers: every target, the tests included; a report is an error (no recovery), so a run
# with one fails (tests/sanitizer-env.sh gives the runtime options)
if(RCMSIM_SANITIZE)
  # -O1 -g1: fast enough to build on CI's 2 cores, line numbers in the reports
  add_compile_options(-fsanitize=${RCMSIM_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=${RCMSIM_SANITIZE})
  # GCC 12 at -O1 with ASan warns maybe-uninitialized inside libstdc++'s std::function/regex
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(mujoco REQUIRED)
find_package(Threads REQUIRED)
include(cmake/rcmsimMujocoFix.cmake)

# warnings live on an interface target so that every rcmsim target gets the same set
add_library(rcmsim_warnings INTERFACE)
target_compile_options(rcmsim_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${RCMSIM_WERROR}>:-Werror>)

# where the shipped models and scenarios live, for the build tree and for tests
set(RCMSIM_SOURCE_MODEL_DIR "${CMAKE_CURRENT_SOURCE_DIR}/models")
set(RCMSIM_SOURCE_SCENARIO_DIR "${CMAKE_CURRENT_SOURCE_DIR}/scenarios")

include(cmake/rcmsim_helpers.cmake)

add_subdirectory(src/control)
add_subdirectory(src/description)
add_subdirectory(src/sim)
add_subdirectory(src/scenario)
add_subdirectory(src/run)
add_subdirectory(src/render)
add_subdirectory(src/plot)
add_subdirectory(src/app)
add_subdirectory(src/viewer)
add_subdirectory(src/cli)
if(RCMSIM_PYTHON)
  if(NOT pybind11_FOUND OR NOT Python3_FOUND)
    message(FATAL_ERROR "RCMSIM_PYTHON=ON needs pybind11-dev and python3-dev (tools/install-deps.sh)")
  endif()
endif()

if(RCMSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(RCMSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(RCMSIM_PYTHON)
  add_subdirectory(python)
endif()

# install rules and the exported package, so that find_package(rcmsim) works
install(DIRECTORY include/rcmsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rcmsim/models)
install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rcmsim/scenarios)
install(EXPORT rcmsimTargets NAMESPACE rcmsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rcmsim)
configure_package_config_file(cmake/rcmsimConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/rcmsimConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rcmsim)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/rcmsimConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/rcmsimConfig.cmake"
              cmake/rcmsimMujocoFix.cmake
              "${CMAKE_CURRENT_BINARY_DIR}/rcmsimConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rcmsim)
