// Streams one CSV row per logged control step to disk, in constant memory.
#pragma once

#include <array>
#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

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
  control::JointVector q_rad{control::JointVector::Zero(control::kMaxArmDof)};  ///< rad, one per joint
  control::JointVector qd_cmd_rad_s{control::JointVector::Zero(control::kMaxArmDof)};  ///< rad/s
  double trocar_force_n{0.0};         ///< N, tool-on-trocar contact force (NaN in kinematic mode)
  double trocar_displacement_m{0.0};  ///< m, trocar body from rest (NaN in kinematic mode)
  int status{0};                      ///< controller status code (see docs/controller.md)
  double speed_scale{1.0};            ///< 1, time scale sigma of the secondary task
  bool limited{false};                ///< the safety net changed the command this step
  // the controller's own view (belief): what it measured against the incision it targets
  double belief_rcm_error_m{0.0};     ///< m, its incision estimate to the axis from its joints
  double belief_path_error_m{0.0};    ///< m, its path projection's distance (NaN in approach)
  Eigen::Vector3d belief_p_WR{Eigen::Vector3d::Zero()};  ///< m, world: its incision estimate
  /// the trocar's joints: trocar_x, _y, _z (m) and tilt_x, _y (rad) (NaN in kinematic mode)
  std::array<double, 5> trocar_q{};
  double perturbation_n{0.0};         ///< N, a push from outside over the last period
  double clearance_m{0.0};            ///< m, the arm's clearance to patient and table (NaN: none)
};

/// Writes "<dir>/timeseries.csv" through an AtomicFile: the file gets its final name on
/// finish(), so an interrupted run leaves no half-written CSV under that name.
///
/// Formatting (std::to_chars, the shortest round-trip representation) and writing run on a
/// writer thread, off the control loop: write() copies the row into a chunk of kChunkRows rows,
/// and a full chunk is handed to the thread (one mutex hand-over per chunk). kChunks chunks
/// rotate, so memory is constant (about 0.4 MB) and rows reach the disk at most a few chunks
/// behind the run; write() waits only when the thread is kChunks chunks behind. The bytes are
/// those of formatting every row in order on one thread. Nothing allocates per row.
class TimeseriesWriter {
 public:
  static constexpr int kChunkRows = 512;  ///< rows per hand-over
  static constexpr int kChunks = 4;       ///< chunks in rotation

  /// Opens the temporary file, writes the header and starts the writer thread; throws
  /// std::runtime_error on failure.
  explicit TimeseriesWriter(const std::string& path, int dof = control::kMaxArmDof);
  /// Stops the writer thread; without finish() the temporary file is removed.
  ~TimeseriesWriter();
  TimeseriesWriter(const TimeseriesWriter&) = delete;
  TimeseriesWriter& operator=(const TimeseriesWriter&) = delete;

  /// Appends one row (copied; formatted and written later, in order); throws std::logic_error
  /// after finish().
  void write(const TimeseriesRow& row);
  /// Writes the remaining rows, stops the thread, flushes and renames into place; throws
  /// std::runtime_error when a write failed, std::logic_error when called twice.
  void finish();
  /// Number of rows appended.
  long long rows() const { return rows_; }
  /// The CSV header line (without newline).
  static std::string header(int dof = control::kMaxArmDof);
  /// Formats `row` as one CSV line with its newline into `buf` (at least 2048 chars); returns
  /// the length. The fields are rowValues()'s, a non-finite one left empty.
  static std::size_t formatRow(const TimeseriesRow& row, char* buf);
  /// The number of columns of a run of a `dof`-joint arm.
  static int columnCount(int dof);
  /// The row's values in header() order (phase, status and limited as numbers) into `out`
  /// (columnCount(dof) of them, dof = row.q_rad.size()); returns how many. What the Python
  /// API's timeseries arrays hold.
  static int rowValues(const TimeseriesRow& row, double* out);

 private:
  struct Chunk {
    std::array<TimeseriesRow, kChunkRows> rows;
    int n{0};
  };
  void handOver();
  void writerLoop();
  void stopThread();

  AtomicFile file_;
  std::unique_ptr<Chunk[]> chunks_;
  long long rows_{0};
  bool finished_{false};  // finish() was called (owner thread only)
  // shared with the writer thread, under mutex_: chunks handed over and chunks written (chunk
  // k lives in slot k % kChunks)
  std::mutex mutex_;
  std::condition_variable cv_;
  long long handed_{0};
  long long written_{0};
  bool stop_{false};
  bool write_failed_{false};
  std::thread thread_;
};

}  // namespace rcmsim::run
