// Helpers of the Simulation tests: an episode stepped to its end, recorded as the CSV rows and
// the metrics it gives, so that two episodes can be compared to the bit.
#pragma once

#include <string>

#include "rcmsim/run/runner.hpp"
#include "rcmsim/run/simulation.hpp"
#include "rcmsim/run/timeseries_writer.hpp"

namespace rcmsim::run::test {

/// Every row an episode logs (as timeseries.csv would, every step) and its metrics.
struct Episode {
  std::string csv;      ///< the rows, without the header
  std::string metrics;  ///< metrics.json without the wall-clock times
  RunMetrics m;
};

/// metrics.json of `m` with the wall-clock times (which differ from run to run) zeroed.
inline std::string metricsWithoutWallTimes(RunMetrics m) {
  m.wall_time_s = 0.0;
  m.plant_wall_time_s = 0.0;
  m.controller_wall_time_s = 0.0;
  return metricsToJson(m);
}

/// Appends the CSV row of the simulation's last sample.
inline void appendRow(const Simulation& sim, std::string& csv) {
  TimeseriesRow row;
  fillTimeseriesRow(sim.sample(), row);
  char buf[4096];
  csv.append(buf, TimeseriesWriter::formatRow(row, buf));
}

/// Steps `sim` with its own controller until done().
inline Episode runEpisode(Simulation& sim) {
  Episode e;
  while (!sim.done()) {
    if (sim.step()) appendRow(sim, e.csv);
  }
  e.m = sim.result();
  e.metrics = metricsWithoutWallTimes(e.m);
  return e;
}

}  // namespace rcmsim::run::test
