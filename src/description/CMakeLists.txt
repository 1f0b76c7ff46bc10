# robot description: urdfdom
rcmsim_library(NAME description
  SOURCES urdf_loader.cpp
  PUBLIC_LIBS rcmsim::control
  PRIVATE_LIBS urdfdom::urdfdom_model)
