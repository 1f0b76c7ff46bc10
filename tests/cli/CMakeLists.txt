# eval-style trials of the command line (tests/cli/trials.txt): what a new user types, and
# what rcmsim must answer
rcmsim_test(cli_trials_test cli_trials_test.cpp LIBS rcmsim::app)
target_include_directories(cli_trials_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/app)
target_compile_definitions(cli_trials_test PRIVATE RCMSIM_BINARY="$<TARGET_FILE:rcmsim>")
add_dependencies(cli_trials_test rcmsim)
