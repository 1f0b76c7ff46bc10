// Metrics of one run, accumulated step by step in constant memory, and their JSON form.
#pragma once

#include <string>
#include <vector>

#include "rcmsim/run/drift_series.hpp"
#include "rcmsim/run/running_stats.hpp"
#include "rcmsim/scenario/scenario.hpp"

namespace rcmsim::run {

/// What a run measured. Statistics of the insertion phase cover every control step from the
/// first step in the insertion phase to the end of the run (the path's end, `duration`, or an
/// abort). Units: m, s, N.
struct RunMetrics {
  std::string scenario;             ///< scenario name
  std::string mode;                 ///< "kinematic" | "dynamic"
  std::string integration;          ///< "pose" | "joint" (kinematic), "mujoco-implicitfast" |
                                    ///< "mujoco-implicit" (dynamic)
  bool completed{false};            ///< false when the run aborted
  std::string abort_reason;         ///< empty when completed
  std::string end_reason;           ///< "path_end", "duration", "abort"
  double sim_time_s{0.0};           ///< s, simulated time at the end
  double wall_time_s{0.0};          ///< s, wall-clock time of the control loop
  double plant_wall_time_s{0.0};    ///< s, of which inside the plant's step() (the physics)
  double controller_wall_time_s{0.0};  ///< s, of which inside the controller's step()
  long long control_steps{0};       ///< control steps executed
  /// the arm: <robot name>, the URDF read, its joint count, the tip link
  struct Robot {
    std::string name;
    std::string urdf;
    int dof{0};
    std::string tip_link;
  } robot;

  double approach_duration_s{0.0};        ///< s, time spent in the approach phase
  double approach_final_tip_to_incision_m{0.0};  ///< m, |TR| when the approach ended
  bool reached_insertion{false};          ///< the approach ended

  double insertion_duration_s{0.0};  ///< s, time in insertion (and done) phases
  double path_progress{0.0};         ///< 1, fraction of the path's arc length reached
  RunningStats rcm_error_m;          ///< m, incision point to shaft axis line
  RunningStats path_error_m;         ///< m, tip to reference polyline
  Drift rcm_drift;                   ///< drift of the RCM error over the insertion (slope m/s)
  Drift path_drift;                  ///< drift of the path error over the insertion (slope m/s)
  RunningStats trocar_force_n;       ///< N, tool-on-trocar contact force (dynamic only)
  RunningStats trocar_displacement_m;  ///< m, trocar from rest (dynamic only)
  /// m, the controller's incision point minus the true one (the moving anchor's), norm
  RunningStats incision_estimate_error_m;
  /// m, the trocar's own centre (moved by the mount and pushed by the tool) to the shaft axis
  /// (dynamic only)
  RunningStats rcm_error_trocar_m;
  int seed{1};                       ///< the scenario's seed (sensing noise)
  std::string controller{"task_priority"};  ///< the controller's name (control.method)
  bool has_trocar{false};            ///< dynamic mode: trocar statistics are meaningful
  // the joint command against the limits (finite differences from rest, every step run)
  std::string limits_mode{"enforce"};  ///< "enforce" | "report" (control.limits)
  double max_velocity_ratio{0.0};      ///< 1, max over steps and joints of |qd| / limit
  double max_acceleration_ratio{0.0};  ///< 1, max |a| / limit, a = (qd_k - qd_k-1) / period
  double max_jerk_ratio{0.0};          ///< 1, max |j| / limit, j = (a_k - a_k-1) / period
  long long limited_steps{0};          ///< steps where the safety net changed the command
  long long stop_steps{0};             ///< steps of the controlled stop after an abort
  long long perturbations{0};          ///< pushes from outside (a viewer's Ctrl+drag)
  double perturbation_time_s{0.0};     ///< s, time under a push
  long long settle_steps{0};           ///< steps after the path's end that fade its motion out
  /// the arm's smallest clearance to the patient and table over the run (patient only)
  struct Clearance {
    bool measured{false};  ///< the scenario has a patient
    double min_m{0.0};     ///< m, the smallest distance (signed: < 0 inside)
    std::string link;      ///< the part: an arm link's name, "flange" or "tool"
    std::string body;      ///< "table" or "abdomen"
    double t_s{0.0};       ///< s, when
    /// each part's own smallest distance (measured every 10th control step), base to tool
    struct Part {
      std::string name;
      double min_m{0.0};  ///< m
      std::string body;   ///< "table" or "abdomen"
      double t_s{0.0};    ///< s
    };
    std::vector<Part> parts;
  } clearance;
  /// All three ratios <= 1.
  bool admissible() const {
    return max_velocity_ratio <= 1.0 + 1e-9 && max_acceleration_ratio <= 1.0 + 1e-9 &&
           max_jerk_ratio <= 1.0 + 1e-9;
  }

  std::vector<std::string> expect_failures;  ///< one line per failed `expect` threshold
  bool expect_checked{false};                ///< the scenario had an `expect` section

  /// Real-time factor: sim_time_s / wall_time_s (0 when wall time is 0).
  double realtimeFactor() const { return wall_time_s > 0.0 ? sim_time_s / wall_time_s : 0.0; }
};

/// Checks every threshold of `expect` against `m` and fills m.expect_failures, e.g.
/// "rcm_error_max: measured 6.1e-05 m > expected 5e-05 m". A run that did not reach the
/// insertion phase fails every insertion threshold.
void evaluateExpect(const scenario::ExpectConfig& expect, RunMetrics& m);

/// The metrics.json document (keys as in docs/outputs.md).
std::string metricsToJson(const RunMetrics& m);

/// A short human-readable summary (several lines) for the terminal.
std::string metricsSummary(const RunMetrics& m);

}  // namespace rcmsim::run
