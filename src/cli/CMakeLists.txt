add_executable(rcmsim main.cpp)
target_link_libraries(rcmsim PRIVATE rcmsim::app rcmsim_warnings)
set_target_properties(rcmsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS rcmsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
