# install/consumer check: installs the whole build into a scratch prefix, then configures, builds
# and runs a tiny project that uses find_package(rcmsim). Needs every target built first.
add_test(NAME install_consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh
          ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/consumer
          ${CMAKE_CURRENT_BINARY_DIR}/install_check rcmsim_consumer)
set_tests_properties(install_consumer PROPERTIES LABELS "install;slow" TIMEOUT 900 RESOURCE_LOCK install_tree)

# examples/custom_controller: a user's insertion law, built against the installed package and run
# through the library's runner on the installed default scenario
add_test(NAME example_custom_controller
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh
          ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/examples/custom_controller
          ${CMAKE_CURRENT_BINARY_DIR}/example_custom_controller custom_controller)
set_tests_properties(example_custom_controller PROPERTIES LABELS "install;slow" TIMEOUT 900
                     RESOURCE_LOCK install_tree)
