# The Python package `rcmsim`: bindings (rcmsim._rcmsim, pybind11) over the C++ library and a
# thin layer of Python (docs/python.md). In the build tree it is build/python/rcmsim:
#   PYTHONPATH=build/python python3 -c "import rcmsim"
# `cmake --install` puts it in <prefix>/lib/python3.X/dist-packages, where Debian's python3
# finds it (RCMSIM_PYTHON_INSTALL_DIR changes that).
pybind11_add_module(rcmsim_python MODULE NO_EXTRAS
  src/module.cpp src/scenario_bindings.cpp src/simulation_bindings.cpp src/run_bindings.cpp)
set_target_properties(rcmsim_python PROPERTIES
  OUTPUT_NAME _rcmsim
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/rcmsim"
  CXX_VISIBILITY_PRESET hidden)
# the app library for run folders (figures, video) and the sweep and compare commands
target_link_libraries(rcmsim_python PRIVATE rcmsim::app rcmsim::run yaml-cpp rcmsim_warnings)
target_compile_definitions(rcmsim_python PRIVATE RCMSIM_VERSION="${PROJECT_VERSION}"
                           RCMSIM_SOURCE_MODEL_DIR="${RCMSIM_SOURCE_MODEL_DIR}")

# the pure-Python files, copied beside the module at build time
set(RCMSIM_PY_FILES __init__.py errors.py env.py)
set(py_outputs "")
foreach(f ${RCMSIM_PY_FILES})
  add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/rcmsim/${f}"
    COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/rcmsim/${f}"
            "${CMAKE_CURRENT_BINARY_DIR}/rcmsim/${f}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/rcmsim/${f}")
  list(APPEND py_outputs "${CMAKE_CURRENT_BINARY_DIR}/rcmsim/${f}")
endforeach()
add_custom_target(rcmsim_python_files ALL DEPENDS ${py_outputs})
add_dependencies(rcmsim_python rcmsim_python_files)

set(RCMSIM_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "where cmake --install puts the rcmsim package, relative to the prefix")
if(CMAKE_INSTALL_LIBDIR MATCHES "^lib/")
  # Debian's multiarch libdir (lib/x86_64-linux-gnu) is not where python3 looks
  set(RCMSIM_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
      CACHE STRING "" FORCE)
endif()
install(TARGETS rcmsim_python LIBRARY DESTINATION "${RCMSIM_PYTHON_INSTALL_DIR}/rcmsim")
foreach(f ${RCMSIM_PY_FILES})
  install(FILES "rcmsim/${f}" DESTINATION "${RCMSIM_PYTHON_INSTALL_DIR}/rcmsim")
endforeach()

if(RCMSIM_BUILD_TESTS)
  # pytest from Debian (python3-pytest), under the `python` label; the examples run in it too
  add_test(NAME python_tests
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  set_tests_properties(python_tests PROPERTIES
    LABELS python
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};RCMSIM_SOURCE_DIR=${CMAKE_SOURCE_DIR};RCMSIM_BIN=$<TARGET_FILE:rcmsim>;MPLBACKEND=Agg"
    TIMEOUT 900)
endif()

if(RCMSIM_BUILD_TESTS)
  # the installed package: cmake --install, then import it from the prefix and run
  add_test(NAME python_install
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/python_check.sh ${CMAKE_COMMAND}
            ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_check ${Python3_EXECUTABLE}
            ${RCMSIM_PYTHON_INSTALL_DIR} ${PROJECT_SOURCE_DIR}/scenarios/default.yaml)
  set_tests_properties(python_install PROPERTIES LABELS "install;slow;python" TIMEOUT 900
                       RESOURCE_LOCK install_tree)
endif()
