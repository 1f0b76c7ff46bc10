# rcmsim_library(NAME <name> SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# Defines rcmsim_<name> with the alias rcmsim::<name>, exported for find_package(rcmsim).
function(rcmsim_library)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  set(target rcmsim_${ARG_NAME})
  add_library(${target} ${ARG_SOURCES})
  add_library(rcmsim::${ARG_NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${ARG_NAME})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS}
                        $<BUILD_INTERFACE:rcmsim_warnings>)
  install(TARGETS ${target} EXPORT rcmsimTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# rcmsim_test(<name> <source> LIBS ...): one GoogleTest executable, discovered by ctest.
# LABELS (optional): ctest labels of every test in it (e.g. "scenario", left out of the
# sanitizer tree).
function(rcmsim_test name source)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS" ${ARGN})
  set(labels "")
  if(ARG_LABELS)
    if(RCMSIM_SANITIZE)
      set(labels LABELS "${ARG_LABELS}")
    else()
      set(labels PROPERTIES LABELS "${ARG_LABELS}")
    endif()
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main rcmsim_warnings)
  # shared test helpers: #include "support/..."
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    RCMSIM_MODEL_DIR="${RCMSIM_SOURCE_MODEL_DIR}"
    RCMSIM_SCENARIO_DIR="${RCMSIM_SOURCE_SCENARIO_DIR}"
    RCMSIM_TEST_DIR="${PROJECT_SOURCE_DIR}/tests")
  if(RCMSIM_SANITIZE)
    # third-party leaks at exit (tests/sanitizers/lsan.supp); the processes a test starts
    # (the rcmsim binary) inherit it
    # each property value a single item: gtest_discover_tests passes PROPERTIES on as a flat
    # list, so a list value ("A;B") would shift every name and value after it (it did: the
    # second variable and the labels were lost)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp:print_suppressions=0"
      ENVIRONMENT_MODIFICATION "UBSAN_OPTIONS=set:print_stacktrace=1"
      ${labels})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 ${labels})
  endif()
endfunction()
