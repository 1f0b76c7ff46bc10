# scenario files: strict YAML loader and validation. yaml-cpp stays private (no yaml-cpp type in
# a public header); the control core is public for ArmModel / JointVector.
rcmsim_library(NAME scenario
  SOURCES scenario_error.cpp param_override.cpp scenario.cpp path_points.cpp
          path_csv.cpp arm_check.cpp scenario_loader.cpp yaml_reader.cpp did_you_mean.cpp
          message_format.cpp scenario_yaml.cpp settings.cpp geometry_warnings.cpp
  PUBLIC_LIBS rcmsim::control
  PRIVATE_LIBS yaml-cpp)
