# rcmsim_bench: Google Benchmark suite (docs/performance.md says how to run it)
add_executable(rcmsim_bench rcmsim_bench.cpp render_bench.cpp viewer_bench.cpp)
target_link_libraries(rcmsim_bench PRIVATE rcmsim::run rcmsim::render rcmsim::description rcmsim::viewer_core rcmsim::app benchmark::benchmark rcmsim_warnings)
target_compile_definitions(rcmsim_bench PRIVATE
  RCMSIM_MODEL_DIR="${RCMSIM_SOURCE_MODEL_DIR}" RCMSIM_SCENARIO_DIR="${RCMSIM_SOURCE_SCENARIO_DIR}")
set_target_properties(rcmsim_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
