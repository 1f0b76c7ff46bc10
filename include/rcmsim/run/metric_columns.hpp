// The run metrics that tables show (sweep.csv, compare.csv and .md, `rcmsim test`): one list,
// each with its column name, its metrics.json key, a short label, its unit and its value.
#pragma once

#include <string>
#include <vector>

#include "rcmsim/run/run_metrics.hpp"

namespace rcmsim::run {

/// One metric as a table column.
struct MetricColumn {
  const char* name;      ///< column name, the unit in it: "rcm_error_max_m"
  const char* json_key;  ///< its dotted key in metrics.json: "insertion.rcm_error_m.max"
  const char* label;     ///< short name for tables and messages: "rcm_max"
  const char* unit;      ///< "m", "N", "m/s" or "" (dimensionless)
  /// its value in a run's metrics; NaN where it was never measured (no insertion, no trocar,
  /// too short for a drift), the same cases metrics.json writes as null
  double (*value)(const RunMetrics& m);
};

/// Every metric column, in the order sweep.csv writes its statistics.
const std::vector<MetricColumn>& metricColumns();
/// The column named `name`; std::logic_error for a name that is not in the list.
const MetricColumn& metricColumn(const std::string& name);

}  // namespace rcmsim::run
