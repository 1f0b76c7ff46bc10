# the control core: Eigen only
rcmsim_library(NAME control
  SOURCES arm_model.cpp kinematics.cpp
  PUBLIC_LIBS Eigen3::Eigen)
