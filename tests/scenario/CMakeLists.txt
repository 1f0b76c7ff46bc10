# tests for rcmsim_scenario (no MuJoCo, no OpenGL; the URDF loader only for the arm checks).
# Targets carry the area prefix: test target names are global (tests/sim has a trocar_frame_test).
rcmsim_test(scenario_loader_test scenario_loader_test.cpp LIBS rcmsim::scenario rcmsim::description)
rcmsim_test(scenario_test scenario_test.cpp LIBS rcmsim::scenario)
rcmsim_test(scenario_param_override_test param_override_test.cpp LIBS rcmsim::scenario)
rcmsim_test(scenario_path_points_test path_points_test.cpp LIBS rcmsim::scenario)
rcmsim_test(scenario_path_csv_test path_csv_test.cpp LIBS rcmsim::scenario)
rcmsim_test(scenario_arm_check_test arm_check_test.cpp LIBS rcmsim::scenario rcmsim::description)
rcmsim_test(scenario_yaml_test scenario_yaml_test.cpp LIBS rcmsim::scenario)
rcmsim_test(scenario_settings_table_test settings_table_test.cpp LIBS rcmsim::scenario)
rcmsim_test(scenario_input_file_test input_file_test.cpp LIBS rcmsim::scenario)
