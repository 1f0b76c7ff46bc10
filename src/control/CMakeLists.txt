# the control core: Eigen only
rcmsim_library(NAME control
  SOURCES arm_model.cpp kinematics.cpp path_fillet.cpp trocar_frame.cpp se3.cpp rcm_metrics.cpp controller_config.cpp
          alignment_task.cpp approach_task.cpp insertion_task.cpp path.cpp path_follower.cpp
          joint_mapping.cpp kinematic_plant.cpp control_stack.cpp commanded_controller.cpp controller.cpp
          command_limits.cpp rate_limiter.cpp command_monitor.cpp speed_scaling.cpp corner_plan.cpp
          incision_estimator.cpp periodic_incision_estimator.cpp joint_state_filter.cpp insertion_law.cpp task_priority_law.cpp
          augmented_jacobian_law.cpp weighted_law.cpp initial_configuration.cpp patient_geometry.cpp
          clearance_task.cpp
  PUBLIC_LIBS Eigen3::Eigen)
