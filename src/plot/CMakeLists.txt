# rcmsim_plot: figures drawn by gnuplot (run as a child process, like ffmpeg): no OpenGL
rcmsim_library(NAME plot
  SOURCES gnuplot.cpp run_figures.cpp heatmap_figure.cpp
  PUBLIC_LIBS Eigen3::Eigen)
