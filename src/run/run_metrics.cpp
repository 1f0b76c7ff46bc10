#include "rcmsim/run/run_metrics.hpp"

#include <cstdio>

#include "rcmsim/run/json_writer.hpp"

namespace rcmsim::run {
namespace {

void check(const std::optional<double>& limit, double measured, const char* key, const char* unit,
           bool at_most, RunMetrics& m) {
  if (!limit) return;
  const bool ok = at_most ? measured <= *limit : measured >= *limit;
  if (ok && m.reached_insertion) return;
  char buf[256];
  if (!m.reached_insertion) {
    std::snprintf(buf, sizeof buf, "%s: the run never reached the insertion phase", key);
  } else {
    std::snprintf(buf, sizeof buf, "%s: measured %.6g %s %s expected %.6g %s", key, measured, unit,
                  at_most ? ">" : "<", *limit, unit);
  }
  m.expect_failures.emplace_back(buf);
}

void drift(JsonWriter& w, const char* key, const Drift& d) {
  if (d.samples < 2) {
    w.key(key).null();
    return;
  }
  w.key(key).beginObject();
  w.key("slope_m_per_s").value(d.slope);
  if (d.has_ratio) {
    w.key("end_over_start").value(d.end_over_start);
  } else {
    w.key("end_over_start").null();
  }
  w.key("window_s").value(d.window_s);
  w.key("samples").value(static_cast<long long>(d.samples));
  w.endObject();
}

void stats(JsonWriter& w, const char* key, const RunningStats& s, bool all) {
  if (s.count() == 0) {  // never measured: null, not a false zero
    w.key(key).null();
    return;
  }
  w.key(key).beginObject();
  if (all) {
    w.key("mean").value(s.mean());
    w.key("std").value(s.stddev());
  }
  w.key("rms").value(s.rms());
  w.key("max").value(s.max());
  w.endObject();
}

}  // namespace

void evaluateExpect(const scenario::ExpectConfig& e, RunMetrics& m) {
  m.expect_failures.clear();
  m.expect_checked = e.rcm_error_max || e.rcm_error_rms || e.path_error_rms || e.path_error_std ||
                     e.path_error_max || e.trocar_force_max || e.path_progress_min ||
                     e.admissible.has_value() || e.rcm_drift_slope_max || e.rcm_drift_ratio_max ||
                     e.rcm_error_trocar_max || e.clearance_min;
  check(e.rcm_error_max, m.rcm_error_m.max(), "rcm_error_max", "m", true, m);
  check(e.rcm_error_rms, m.rcm_error_m.rms(), "rcm_error_rms", "m", true, m);
  check(e.path_error_rms, m.path_error_m.rms(), "path_error_rms", "m", true, m);
  check(e.path_error_std, m.path_error_m.stddev(), "path_error_std", "m", true, m);
  check(e.path_error_max, m.path_error_m.max(), "path_error_max", "m", true, m);
  if (e.trocar_force_max && m.has_trocar) {
    check(e.trocar_force_max, m.trocar_force_n.max(), "trocar_force_max", "N", true, m);
  }
  if (e.rcm_error_trocar_max && m.has_trocar) {
    check(e.rcm_error_trocar_max, m.rcm_error_trocar_m.max(), "rcm_error_trocar_max", "m", true, m);
  }
  check(e.path_progress_min, m.path_progress, "path_progress_min", "", false, m);
  if (e.clearance_min && m.clearance.measured) {
    check(e.clearance_min, m.clearance.min_m, "clearance_min", "m", false, m);
  }
  check(e.rcm_drift_slope_max, m.rcm_drift.slope, "rcm_drift_slope_max", "m/s", true, m);
  if (e.rcm_drift_ratio_max) {
    if (m.reached_insertion && !m.rcm_drift.has_ratio) {
      m.expect_failures.emplace_back(
          "rcm_drift_ratio_max: the insertion was too short (or its start error zero) for the "
          "ratio");
    } else {
      check(e.rcm_drift_ratio_max, m.rcm_drift.end_over_start, "rcm_drift_ratio_max", "", true, m);
    }
  }
  if (e.admissible && *e.admissible != m.admissible()) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "admissible: measured %s (velocity %.4g, acceleration %.4g, jerk %.4g of the "
                  "limits) expected %s",
                  m.admissible() ? "true" : "false", m.max_velocity_ratio,
                  m.max_acceleration_ratio, m.max_jerk_ratio, *e.admissible ? "true" : "false");
    m.expect_failures.emplace_back(buf);
  }
}

std::string metricsToJson(const RunMetrics& m) {
  JsonWriter w;
  w.beginObject();
  w.key("scenario").value(m.scenario);
  w.key("mode").value(m.mode);
  w.key("integration").value(m.integration);
  w.key("controller").value(m.controller);
  w.key("robot").beginObject();
  w.key("name").value(m.robot.name);
  w.key("urdf").value(m.robot.urdf);
  w.key("dof").value(static_cast<long long>(m.robot.dof));
  w.key("tip_link").value(m.robot.tip_link);
  w.endObject();
  w.key("completed").value(m.completed);
  if (m.abort_reason.empty()) {
    w.key("abort_reason").null();
  } else {
    w.key("abort_reason").value(m.abort_reason);
  }
  w.key("end_reason").value(m.end_reason);
  w.key("sim_time_s").value(m.sim_time_s);
  w.key("wall_time_s").value(m.wall_time_s);
  w.key("realtime_factor").value(m.realtimeFactor());
  w.key("plant_wall_time_s").value(m.plant_wall_time_s);
  w.key("controller_wall_time_s").value(m.controller_wall_time_s);
  w.key("control_steps").value(m.control_steps);
  w.key("seed").value(static_cast<long long>(m.seed));
  w.key("approach").beginObject();
  if (m.reached_insertion) {
    w.key("duration_s").value(m.approach_duration_s);
  } else {
    w.key("duration_s").null();  // the approach never ended
  }
  w.key("final_tip_to_incision_m").value(m.approach_final_tip_to_incision_m);
  w.key("completed").value(m.reached_insertion);
  w.endObject();
  w.key("insertion").beginObject();
  if (m.reached_insertion) {
    w.key("duration_s").value(m.insertion_duration_s);
  } else {
    w.key("duration_s").null();
  }
  w.key("path_progress").value(m.path_progress);
  w.key("samples").value(static_cast<long long>(m.rcm_error_m.count()));
  stats(w, "rcm_error_m", m.rcm_error_m, true);
  stats(w, "path_error_m", m.path_error_m, true);
  stats(w, "rcm_error_trocar_m", m.rcm_error_trocar_m, true);
  stats(w, "incision_estimate_error_m", m.incision_estimate_error_m, true);
  drift(w, "rcm_drift", m.rcm_drift);
  drift(w, "path_drift", m.path_drift);
  if (m.has_trocar && m.trocar_force_n.count() > 0) {
    stats(w, "trocar_force_n", m.trocar_force_n, false);
    w.key("trocar_displacement_m").beginObject();
    w.key("max").value(m.trocar_displacement_m.max());
    w.endObject();
  } else {
    w.key("trocar_force_n").null();
    w.key("trocar_displacement_m").null();
  }
  w.endObject();
  w.key("command").beginObject();
  w.key("limits").value(m.limits_mode);
  w.key("max_velocity_ratio").value(m.max_velocity_ratio);
  w.key("max_acceleration_ratio").value(m.max_acceleration_ratio);
  w.key("max_jerk_ratio").value(m.max_jerk_ratio);
  w.key("limited_steps").value(m.limited_steps);
  w.key("stop_steps").value(m.stop_steps);
  w.key("settle_steps").value(m.settle_steps);
  w.key("admissible").value(m.admissible());
  w.endObject();
  // the arm's smallest clearance to the patient and table (null without a patient)
  if (m.clearance.measured && std::isfinite(m.clearance.min_m)) {
    w.key("clearance").beginObject();
    w.key("min_m").value(m.clearance.min_m);
    w.key("link").value(m.clearance.link);
    w.key("body").value(m.clearance.body);
    w.key("t").value(m.clearance.t_s);
    w.key("parts").beginObject();
    for (const RunMetrics::Clearance::Part& p : m.clearance.parts) {
      w.key(p.name).beginObject();
      w.key("min_m").value(p.min_m);
      w.key("body").value(p.body);
      w.key("t").value(p.t_s);
      w.endObject();
    }
    w.endObject();
    w.endObject();
  } else {
    w.key("clearance").null();
  }
  // pushes from outside the run (a viewer's Ctrl+drag): how many, for how long
  w.key("perturbation").beginObject();
  w.key("count").value(m.perturbations);
  w.key("time_s").value(m.perturbation_time_s);
  w.endObject();
  w.key("expect").beginObject();
  w.key("checked").value(m.expect_checked);
  w.key("passed").value(m.expect_failures.empty());
  w.key("failures").beginArray();
  for (const auto& f : m.expect_failures) w.value(f);
  w.endArray();
  w.endObject();
  w.endObject();
  return w.str() + "\n";
}

std::string metricsSummary(const RunMetrics& m) {
  char buf[1024];
  std::string s;
  std::snprintf(buf, sizeof buf,
                "%s (%s, %s): %s after %.3f s sim, %.3f s wall (%.1fx real time; plant %.0f %%)\n",
                m.scenario.c_str(), m.mode.c_str(), m.integration.c_str(),
                m.completed ? m.end_reason.c_str() : ("ABORTED: " + m.abort_reason).c_str(),
                m.sim_time_s, m.wall_time_s, m.realtimeFactor(),
                m.wall_time_s > 0.0 ? 100.0 * m.plant_wall_time_s / m.wall_time_s : 0.0);
  s += buf;
  if (m.reached_insertion) {
    std::snprintf(buf, sizeof buf, "  approach : %.3f s, final tip-to-incision %.3g m\n",
                  m.approach_duration_s, m.approach_final_tip_to_incision_m);
    s += buf;
    std::snprintf(buf, sizeof buf,
                  "  insertion: %.3f s, path progress %.1f %%\n"
                  "  RCM error : max %.3g m, rms %.3g m, std %.3g m\n"
                  "  path error: max %.3g m, rms %.3g m, std %.3g m\n",
                  m.insertion_duration_s, 100.0 * m.path_progress, m.rcm_error_m.max(),
                  m.rcm_error_m.rms(), m.rcm_error_m.stddev(), m.path_error_m.max(),
                  m.path_error_m.rms(), m.path_error_m.stddev());
    s += buf;
    if (m.has_trocar && m.rcm_error_trocar_m.count() > 0) {
      std::snprintf(buf, sizeof buf, "  RCM trocar: max %.3g m, rms %.3g m (the trocar's own centre to the axis)\n",
                    m.rcm_error_trocar_m.max(), m.rcm_error_trocar_m.rms());
      s += buf;
    }
  } else {
    // nothing of the insertion was measured: say so instead of printing zeros
    std::snprintf(buf, sizeof buf,
                  "  approach : not finished after %.3f s, tip-to-incision %.3g m at the end\n"
                  "  insertion: not reached (no RCM or path error measured)\n",
                  m.sim_time_s, m.approach_final_tip_to_incision_m);
    s += buf;
  }
  if (m.completed && m.end_reason == "duration" && m.path_progress < 1.0) {
    std::snprintf(buf, sizeof buf,
                  "  stopped  : at the run's duration (or --max-time) before the path's end, "
                  "%.1f %% of it followed\n",
                  100.0 * m.path_progress);
    s += buf;
  }
  if (m.reached_insertion) {
    char ratio_rcm[32] = "-", ratio_path[32] = "-";
    if (m.rcm_drift.has_ratio) std::snprintf(ratio_rcm, sizeof ratio_rcm, "%.3g", m.rcm_drift.end_over_start);
    if (m.path_drift.has_ratio) std::snprintf(ratio_path, sizeof ratio_path, "%.3g", m.path_drift.end_over_start);
    std::snprintf(buf, sizeof buf,
                  "  drift     : RCM slope %.3g m/s, end/start %s; path slope %.3g m/s, end/start %s\n",
                  m.rcm_drift.slope, ratio_rcm, m.path_drift.slope, ratio_path);
    s += buf;
  }
  if (m.incision_estimate_error_m.count() > 0 && m.incision_estimate_error_m.max() > 0.0) {
    std::snprintf(buf, sizeof buf, "  incision  : estimate off the true incision by max %.3g m, rms %.3g m\n",
                  m.incision_estimate_error_m.max(), m.incision_estimate_error_m.rms());
    s += buf;
  }
  if (m.has_trocar && m.trocar_force_n.count() > 0) {
    std::snprintf(buf, sizeof buf, "  trocar    : force max %.3g N, rms %.3g N; displacement max %.3g m\n",
                  m.trocar_force_n.max(), m.trocar_force_n.rms(), m.trocar_displacement_m.max());
    s += buf;
  }
  std::snprintf(buf, sizeof buf,
                "  command   : %s (%s); of the limits: velocity %.3g, acceleration %.3g, jerk "
                "%.3g; safety net %lld steps\n",
                m.admissible() ? "admissible" : "NOT ADMISSIBLE", m.limits_mode.c_str(),
                m.max_velocity_ratio, m.max_acceleration_ratio, m.max_jerk_ratio,
                m.limited_steps);
  s += buf;
  if (m.clearance.measured && std::isfinite(m.clearance.min_m)) {
    std::snprintf(buf, sizeof buf, "  clearance : min %.3g m, %s to the %s at t = %.3f s\n",
                  m.clearance.min_m, m.clearance.link.c_str(), m.clearance.body.c_str(),
                  m.clearance.t_s);
    s += buf;
  }
  if (m.perturbations > 0) {
    std::snprintf(buf, sizeof buf, "  pushed    : %lld push(es) from outside, %.3f s in all\n",
                  m.perturbations, m.perturbation_time_s);
    s += buf;
  }
  if (m.expect_checked) {
    s += m.expect_failures.empty() ? "  expect    : all thresholds passed\n"
                                   : "  expect    : FAILED\n";
    for (const auto& f : m.expect_failures) s += "    - " + f + "\n";
  }
  return s;
}

}  // namespace rcmsim::run
