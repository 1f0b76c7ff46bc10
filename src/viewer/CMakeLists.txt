# rcmsim_viewer_core: what the viewer computes without a display (replay log, pacing, HUD text),
# tested in the ordinary suite; rcmsim-view: the GLFW window, built only when GLFW is found, so
# that rcmsim, the tests and CI need no display library.
rcmsim_library(NAME viewer_core
  SOURCES replay_log.cpp replay_cursor.cpp pacer.cpp hud_text.cpp
  PUBLIC_LIBS rcmsim::run rcmsim::render)

# a sanitizer tree builds no window: its GUI tests are not run there (tests/viewer/CMakeLists.txt)
find_package(glfw3 3.3 QUIET)
if(glfw3_FOUND AND NOT RCMSIM_SANITIZE)
  add_executable(rcmsim-view view_main.cpp glfw_window.cpp viewer_app.cpp live_source.cpp replay_source.cpp)
  target_link_libraries(rcmsim-view PRIVATE rcmsim::viewer_core rcmsim::app glfw rcmsim_warnings)
  set_target_properties(rcmsim-view PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  install(TARGETS rcmsim-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
elseif(NOT glfw3_FOUND)
  message(STATUS "rcmsim: GLFW not found (libglfw3-dev): rcmsim-view, the `rcmsim view` window, is not built")
endif()
