// Streams one CSV row per logged control step to disk, in constant memory.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "rcmsim/control/arm_model.hpp"
#include "rcmsim/run/atomic_file.hpp"

namespace rcmsim::run {

/// One row of timeseries.csv. Units are in the column names.
struct TimeseriesRow {
  double t_s{0.0};                    ///< s, simulated time
  int phase{0};                       ///< 0 approach, 1 insertion, 2 done
  double rcm_error_m{0.0};            ///< m, nominal incision point to shaft axis line
  double path_error_m{0.0};           ///< m, tool tip to reference polyline (NaN in approach)
  double alignment_error{0.0};        ///< |e1| (dimensionless, sine of the misalignment)
  double tip_to_incision_m{0.0};      ///< m
  double path_progress{0.0};          ///< fraction of the path length, 0..1
  Eigen::Vector3d p_WT{Eigen::Vector3d::Zero()};  ///< m, tool tip in world
  control::JointVector q_rad{control::JointVector::Zero()};
  control::JointVector qd_cmd_rad_s{control::JointVector::Zero()};
  double trocar_force_n{0.0};         ///< N, tool-on-trocar contact force (NaN in kinematic mode)
  double trocar_displacement_m{0.0};  ///< m, trocar body from rest (NaN in kinematic mode)
  int status{0};                      ///< controller status code (see docs/controller.md)
};

/// Writes "<dir>/timeseries.csv" through an AtomicFile: the file gets its final name on
/// finish(), so an interrupted run leaves no half-written CSV under that name. Formatting uses
/// std::to_chars (shortest round-trip representation) into a fixed buffer: no allocation per row.
class TimeseriesWriter {
 public:
  /// Opens the temporary file and writes the header; throws std::runtime_error on failure.
  explicit TimeseriesWriter(const std::string& path);
  /// Appends one row.
  void write(const TimeseriesRow& row);
  /// Flushes and renames into place.
  void finish();
  /// Number of rows written.
  long long rows() const { return rows_; }
  /// The CSV header line (without newline).
  static std::string header();

 private:
  void put(double x);
  void put(int x);
  AtomicFile file_;
  std::array<char, 2048> buf_{};
  std::size_t len_{0};
  long long rows_{0};
};

}  // namespace rcmsim::run
