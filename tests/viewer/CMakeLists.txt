# the viewer's display-free parts (replay log, pacing, HUD text), in the ordinary suite
foreach(t replay_log replay_cursor pacer hud_text)
  rcmsim_test(viewer_${t}_test ${t}_test.cpp LIBS rcmsim::viewer_core rcmsim::app)
endforeach()

# the window itself under Xvfb, driven by xdotool (docs/viewer.md): label gui; each case is
# skipped, saying why, without rcmsim-view (libglfw3-dev), Xvfb or xdotool. Not in a sanitizer
# tree: Mesa's and GLFW's own allocations would be reported there, not rcmsim's.
if(NOT RCMSIM_SANITIZE)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  foreach(c no_display bad_input live_run_is_rcmsim_run opens_and_draws pause step_restart push replay_matches_render close_writes_outputs)
    add_test(NAME gui_${c}
      COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/viewer_gui_test.py $<TARGET_FILE:rcmsim>
              ${RCMSIM_SOURCE_SCENARIO_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gui ${c})
    set_tests_properties(gui_${c} PROPERTIES LABELS "gui" TIMEOUT 300 SKIP_RETURN_CODE 77)
  endforeach()
endif()
