// A finished run's timeseries.csv in memory, for a replay: the state at any instant, found by
// bisection and interpolated between the logged rows.
#pragma once

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

#include "rcmsim/control/arm_model.hpp"

namespace rcmsim::viewer {

/// What a replay shows at one instant. The joints (arm and trocar) are interpolated linearly
/// between the two rows around t; every other value is the row at or before t (a recorded value,
/// never one made up between samples).
struct ReplayState {
  double t_s{0.0};                  ///< s, the instant shown
  double row_t_s{0.0};              ///< s, the time of the row at or before t_s
  long long row{0};                 ///< its index (0 = first data row)
  int phase{0};                     ///< 0 approach, 1 insertion, 2 done
  double rcm_error_m{0.0};          ///< m
  double path_error_m{0.0};         ///< m (NaN in the approach)
  double trocar_force_n{0.0};       ///< N (NaN in kinematic mode)
  double speed_scale{1.0};          ///< 1
  bool limited{false};              ///< the safety net changed the command at that row
  long long limited_rows{0};        ///< rows with `limited` up to and including that row
  double perturbation_n{0.0};       ///< N, a push from outside at that row
  Eigen::Vector3d p_WT{Eigen::Vector3d::Zero()};  ///< m, the tool tip (world)
  control::JointVector q;           ///< rad, the arm's joints (interpolated)
  control::JointVector qd_cmd;      ///< rad/s, the command at that row
  std::array<double, 5> trocar_q{};  ///< m, m, m, rad, rad (interpolated; NaN: kinematic)
};

/// The rows of a timeseries.csv (docs/outputs.md) of a `dof`-joint arm, read with the column
/// list that run::TimeseriesWriter writes: the file's header must be exactly that list (a CSV
/// from an rcmsim with other columns is refused, saying so).
class ReplayLog {
 public:
  /// Reads `csv_path`; throws std::runtime_error with one line naming the file (and the line,
  /// for a bad row): missing, empty, another header, a row with another field count or a field
  /// that is not a number, times not increasing.
  ReplayLog(const std::string& csv_path, int dof);

  /// Number of rows.
  long long rows() const { return static_cast<long long>(t_.size()); }
  /// s, the first and last rows' times.
  double startTime() const { return t_.front(); }
  double endTime() const { return t_.back(); }
  /// The time of row i.
  double timeOf(long long i) const { return t_[static_cast<std::size_t>(i)]; }
  /// The state at t (clamped to [startTime, endTime]) into `out` (no allocation once `out` has
  /// been filled once). O(log rows).
  void at(double t_s, ReplayState& out) const;
  /// The row at or before t (0 before the first). O(log rows).
  long long rowAt(double t_s) const;
  /// The tool tip of row i (world, m).
  Eigen::Vector3d tipOf(long long i) const;

 private:
  int dof_;
  int columns_;
  std::vector<double> t_;       // the time column
  std::vector<double> values_;  // rows x columns, row-major
  std::vector<long long> limited_before_;  // rows with `limited` up to and including each row
  int c_phase_, c_rcm_, c_path_, c_tip_, c_q_, c_qd_, c_force_, c_scale_, c_limited_, c_trocar_,
      c_push_, c_status_;
};

}  // namespace rcmsim::viewer
