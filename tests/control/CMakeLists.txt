# tests for rcmsim_control
set(_ctl_tests se3 rcm_metrics controller_config alignment_task approach_task insertion_task path
    path_follower path_fillet trocar_frame joint_mapping kinematic_plant control_stack
    paper_replication rate_limiter command_monitor speed_scaling corner_plan command_limits
    incision_estimator periodic_incision_estimator joint_state_filter insertion_law initial_configuration patient_geometry
    clearance_task)
# the allocation check replaces the global operator new, which the sanitizers own: normal builds
if(NOT RCMSIM_SANITIZE)
  list(APPEND _ctl_tests control_stack_alloc)
endif()
foreach(t IN LISTS _ctl_tests)
  rcmsim_test(control_${t}_test ${t}_test.cpp LIBS rcmsim::control rcmsim::description)
endforeach()
