# docs/sweeps.md's recipes run for real: GNU parallel, and a single-node Slurm cluster the test
# starts itself. Exit 77 marks a skip (the packages are missing), with the reason printed.
foreach(t parallel_sweep slurm_sweep)
  add_test(NAME cluster_${t}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}_test.sh $<TARGET_FILE:rcmsim>
            ${RCMSIM_SOURCE_SCENARIO_DIR} ${PROJECT_SOURCE_DIR}/tools ${CMAKE_CURRENT_BINARY_DIR}/${t})
  set_tests_properties(cluster_${t} PROPERTIES LABELS "cluster;slow" TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
set_tests_properties(cluster_slurm_sweep PROPERTIES RESOURCE_LOCK slurm_ports)
