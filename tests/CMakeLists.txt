add_subdirectory(control)
add_subdirectory(description)
add_subdirectory(sim)
add_subdirectory(scenario)
add_subdirectory(run)
add_subdirectory(render)
add_subdirectory(plot)
add_subdirectory(cluster)
add_subdirectory(app)
add_subdirectory(cli)
add_subdirectory(viewer)
add_subdirectory(install)

# the benchmark tables in docs/*.md (tools/bench_figures.py --write regenerates them; timings
# are not compared, only that every row still names a benchmark of rcmsim_bench)
if(RCMSIM_BUILD_BENCH)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME bench_figures_spec
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/bench_figures.py
                   --bench $<TARGET_FILE:rcmsim_bench>)
  set_tests_properties(bench_figures_spec PROPERTIES LABELS "docs" TIMEOUT 60)
endif()

# the measured figures quoted in docs/*.md tables and in the scenarios' expect comments are
# rerun and compared (2 %): tools/doc_figures.py --write regenerates them
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME doc_figures
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/doc_figures.py
                 --rcmsim $<TARGET_FILE:rcmsim>)
set_tests_properties(doc_figures PROPERTIES LABELS "docs;scenario" TIMEOUT 300)
add_subdirectory(fuzz)
