#include "rcmsim/run/metric_columns.hpp"

#include <limits>
#include <stdexcept>

namespace rcmsim::run {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// the insertion's statistics exist once the insertion was reached; the trocar's in dynamic mode
double ins(const RunMetrics& m, double x) { return m.reached_insertion ? x : kNaN; }
double trocar(const RunMetrics& m, double x) { return m.reached_insertion && m.has_trocar ? x : kNaN; }

}  // namespace

const std::vector<MetricColumn>& metricColumns() {
  static const std::vector<MetricColumn> columns = {
      {"rcm_error_max_m", "insertion.rcm_error_m.max", "rcm_max", "m",
       [](const RunMetrics& m) { return ins(m, m.rcm_error_m.max()); }},
      {"rcm_error_rms_m", "insertion.rcm_error_m.rms", "rcm_rms", "m",
       [](const RunMetrics& m) { return ins(m, m.rcm_error_m.rms()); }},
      {"rcm_error_mean_m", "insertion.rcm_error_m.mean", "rcm_mean", "m",
       [](const RunMetrics& m) { return ins(m, m.rcm_error_m.mean()); }},
      {"rcm_error_std_m", "insertion.rcm_error_m.std", "rcm_std", "m",
       [](const RunMetrics& m) { return ins(m, m.rcm_error_m.stddev()); }},
      {"path_error_max_m", "insertion.path_error_m.max", "path_max", "m",
       [](const RunMetrics& m) { return ins(m, m.path_error_m.max()); }},
      {"path_error_rms_m", "insertion.path_error_m.rms", "path_rms", "m",
       [](const RunMetrics& m) { return ins(m, m.path_error_m.rms()); }},
      {"path_error_mean_m", "insertion.path_error_m.mean", "path_mean", "m",
       [](const RunMetrics& m) { return ins(m, m.path_error_m.mean()); }},
      {"path_error_std_m", "insertion.path_error_m.std", "path_std", "m",
       [](const RunMetrics& m) { return ins(m, m.path_error_m.stddev()); }},
      {"trocar_force_max_n", "insertion.trocar_force_n.max", "force_max", "N",
       [](const RunMetrics& m) { return trocar(m, m.trocar_force_n.max()); }},
      {"trocar_force_rms_n", "insertion.trocar_force_n.rms", "force_rms", "N",
       [](const RunMetrics& m) { return trocar(m, m.trocar_force_n.rms()); }},
      {"trocar_displacement_max_m", "insertion.trocar_displacement_m.max", "trocar_disp_max", "m",
       [](const RunMetrics& m) { return trocar(m, m.trocar_displacement_m.max()); }},
      {"rcm_error_trocar_max_m", "insertion.rcm_error_trocar_m.max", "rcm_trocar_max", "m",
       [](const RunMetrics& m) { return trocar(m, m.rcm_error_trocar_m.max()); }},
      {"incision_estimate_error_max_m", "insertion.incision_estimate_error_m.max",
       "estimate_max", "m",
       [](const RunMetrics& m) { return ins(m, m.incision_estimate_error_m.max()); }},
      {"rcm_drift_slope_m_per_s", "insertion.rcm_drift.slope_m_per_s", "rcm_drift_slope", "m/s",
       [](const RunMetrics& m) { return m.rcm_drift.samples >= 2 ? m.rcm_drift.slope : kNaN; }},
      {"rcm_drift_end_over_start", "insertion.rcm_drift.end_over_start", "rcm_drift_ratio", "",
       [](const RunMetrics& m) {
         return m.rcm_drift.samples >= 2 && m.rcm_drift.has_ratio ? m.rcm_drift.end_over_start : kNaN;
       }},
  };
  return columns;
}

const MetricColumn& metricColumn(const std::string& name) {
  for (const MetricColumn& c : metricColumns()) {
    if (name == c.name) return c;
  }
  throw std::logic_error("no metric column '" + name + "'");
}

}  // namespace rcmsim::run
