# tests for the command line (rcmsim::app): they drive the built rcmsim binary as a user would
foreach(t cli_bad_input cli_run cli_sweep cli_command_limits cli_suite cli_disturbance cli_hardening
        cli_compare cli_robot)
  rcmsim_test(${t}_test ${t}_test.cpp LIBS rcmsim::app)
  target_compile_definitions(${t}_test PRIVATE RCMSIM_BINARY="$<TARGET_FILE:rcmsim>")
  add_dependencies(${t}_test rcmsim)
endforeach()
# whole runs of every shipped scenario through baseline and test (label scenario: not in the
# sanitizer tree, which the unit and command-line tests cover)
rcmsim_test(cli_suite_shipped_test cli_suite_shipped_test.cpp LIBS rcmsim::app LABELS scenario)
target_compile_definitions(cli_suite_shipped_test PRIVATE RCMSIM_BINARY="$<TARGET_FILE:rcmsim>")
add_dependencies(cli_suite_shipped_test rcmsim)
# report.html through headless Chromium (skipped where /usr/bin/chromium is missing)
find_path(RCMSIM_TEST_LODEPNG_INCLUDE_APP lodepng.h REQUIRED)
find_library(RCMSIM_TEST_LODEPNG_LIB_APP lodepng REQUIRED)
rcmsim_test(report_page_test report_page_test.cpp LIBS rcmsim::app ${RCMSIM_TEST_LODEPNG_LIB_APP})
target_include_directories(report_page_test PRIVATE ${RCMSIM_TEST_LODEPNG_INCLUDE_APP})
target_compile_definitions(report_page_test PRIVATE RCMSIM_BINARY="$<TARGET_FILE:rcmsim>")
add_dependencies(report_page_test rcmsim)
rcmsim_test(sweep_grid_test sweep_grid_test.cpp LIBS rcmsim::app)
rcmsim_test(folder_run_test folder_run_test.cpp LIBS rcmsim::app)
rcmsim_test(command_table_test command_table_test.cpp LIBS rcmsim::app)
rcmsim_test(sweep_plot_test sweep_plot_test.cpp LIBS rcmsim::app)
target_compile_definitions(sweep_plot_test PRIVATE RCMSIM_BINARY="$<TARGET_FILE:rcmsim>")
add_dependencies(sweep_plot_test rcmsim)

# every shipped scenario is a regression test: it must meet its own `expect` thresholds
# (exit 0) within a shortened run that still goes well into the insertion
file(GLOB _scenarios RELATIVE ${RCMSIM_SOURCE_SCENARIO_DIR} ${RCMSIM_SOURCE_SCENARIO_DIR}/*.yaml)
foreach(sc IN LISTS _scenarios)
  get_filename_component(_name ${sc} NAME_WE)
  add_test(NAME scenario_expect_${_name}
    COMMAND rcmsim run ${RCMSIM_SOURCE_SCENARIO_DIR}/${sc} --quiet --no-plots
            --out ${CMAKE_CURRENT_BINARY_DIR}/scenario_runs/${_name})
  set_tests_properties(scenario_expect_${_name} PROPERTIES LABELS "scenario" TIMEOUT 300)
endforeach()

# implicitfast against MuJoCo's implicit integrator on every shipped dynamic scenario (~8 s)
rcmsim_test(scenario_integrators_test scenario_integrators_test.cpp LIBS rcmsim::run
            LABELS scenario)
