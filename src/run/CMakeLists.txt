# the scenario runner: scenario -> model -> controller -> plant -> metrics
rcmsim_library(NAME run
  SOURCES running_stats.cpp json_writer.cpp atomic_file.cpp timeseries_writer.cpp run_metrics.cpp
          model_paths.cpp metric_columns.cpp run_outcome.cpp runner.cpp simulation.cpp simulation_setup.cpp plant.cpp drift_series.cpp json_reader.cpp robot_setup.cpp
  PUBLIC_LIBS rcmsim::control rcmsim::scenario rcmsim::sim rcmsim::description
  PRIVATE_LIBS Threads::Threads)
target_compile_definitions(rcmsim_run PRIVATE RCMSIM_SOURCE_MODEL_DIR="${RCMSIM_SOURCE_MODEL_DIR}")
