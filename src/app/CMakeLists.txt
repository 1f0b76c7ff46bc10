# the command-line application: run/validate/render/sweep glue over run + render
rcmsim_library(NAME app
  SOURCES cli.cpp arg_parser.cpp scenario_input.cpp plot_collector.cpp video_observer.cpp
          run_command.cpp robot_commands.cpp sweep_grid.cpp sweep_runner.cpp sweep_command.cpp sweep_plot.cpp
          regression_suite.cpp suite_command.cpp interrupt.cpp csv_record.cpp
          compare_command.cpp html_report.cpp run_folder.cpp folder_run.cpp view_command.cpp
  PUBLIC_LIBS rcmsim::run rcmsim::render rcmsim::plot Threads::Threads)
target_compile_definitions(rcmsim_app PRIVATE RCMSIM_VERSION="${PROJECT_VERSION}")
