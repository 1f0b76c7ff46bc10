# tests for rcmsim_run (runner, metrics, outputs)
rcmsim_test(running_stats_test running_stats_test.cpp LIBS rcmsim::run)
rcmsim_test(json_writer_test json_writer_test.cpp LIBS rcmsim::run)
rcmsim_test(timeseries_writer_test timeseries_writer_test.cpp LIBS rcmsim::run)
