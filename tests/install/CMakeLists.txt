# install/consumer check: installs the whole build into a scratch prefix, then configures, builds
# and runs a tiny project that uses find_package(rcmsim). Needs every target built first.
add_test(NAME install_consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh
          ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/consumer
          ${CMAKE_CURRENT_BINARY_DIR}/install_check)
set_tests_properties(install_consumer PROPERTIES LABELS "install;slow" TIMEOUT 900)
