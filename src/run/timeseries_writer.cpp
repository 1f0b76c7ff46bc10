#include "rcmsim/run/timeseries_writer.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace rcmsim::run {

std::string TimeseriesWriter::header(int dof) {
  std::string h =
      "t_s,phase,rcm_error_m,path_error_m,alignment_error,tip_to_incision_m,path_progress,"
      "tip_x_m,tip_y_m,tip_z_m";
  for (int i = 1; i <= dof; ++i) h += ",q" + std::to_string(i) + "_rad";
  for (int i = 1; i <= dof; ++i) h += ",qd_cmd" + std::to_string(i) + "_rad_s";
  h += ",trocar_force_n,trocar_displacement_m,status,speed_scale,limited";
  h += ",belief_rcm_error_m,belief_path_error_m,belief_incision_x_m,belief_incision_y_m,"
       "belief_incision_z_m";
  h += ",trocar_x_m,trocar_y_m,trocar_z_m,trocar_tilt_x_rad,trocar_tilt_y_rad,perturbation_n";
  h += ",clearance_m";
  return h;
}

namespace {

// appends one value (',' first unless at the start); non-finite values leave the field empty
std::size_t put(char* buf, std::size_t len, double x) {
  if (len > 0) buf[len++] = ',';
  if (!std::isfinite(x)) return len;
  const auto res = std::to_chars(buf + len, buf + 2048, x);
  return static_cast<std::size_t>(res.ptr - buf);
}

}  // namespace

int TimeseriesWriter::columnCount(int dof) { return 27 + 2 * dof; }

int TimeseriesWriter::rowValues(const TimeseriesRow& r, double* out) {
  int n = 0;
  out[n++] = r.t_s;
  out[n++] = r.phase;
  out[n++] = r.rcm_error_m;
  out[n++] = r.path_error_m;
  out[n++] = r.alignment_error;
  out[n++] = r.tip_to_incision_m;
  out[n++] = r.path_progress;
  for (int i = 0; i < 3; ++i) out[n++] = r.p_WT[i];
  for (int i = 0; i < r.q_rad.size(); ++i) out[n++] = r.q_rad[i];
  for (int i = 0; i < r.qd_cmd_rad_s.size(); ++i) out[n++] = r.qd_cmd_rad_s[i];
  out[n++] = r.trocar_force_n;
  out[n++] = r.trocar_displacement_m;
  out[n++] = r.status;
  out[n++] = r.speed_scale;
  out[n++] = r.limited ? 1.0 : 0.0;
  out[n++] = r.belief_rcm_error_m;
  out[n++] = r.belief_path_error_m;
  for (int i = 0; i < 3; ++i) out[n++] = r.belief_p_WR[i];
  for (double v : r.trocar_q) out[n++] = v;
  out[n++] = r.perturbation_n;
  out[n++] = r.clearance_m;
  return n;
}

std::size_t TimeseriesWriter::formatRow(const TimeseriesRow& r, char* buf) {
  // one list of the columns: rowValues(); the integers among them (phase, status, limited)
  // are written by to_chars as integers ("1", not "1.0")
  std::array<double, 27 + 2 * control::kMaxArmDof> v{};
  const int count = rowValues(r, v.data());
  std::size_t n = 0;
  for (int i = 0; i < count; ++i) n = put(buf, n, v[static_cast<std::size_t>(i)]);
  buf[n++] = '\n';
  return n;
}

TimeseriesWriter::TimeseriesWriter(const std::string& path, int dof)
    : file_(path), chunks_(new Chunk[kChunks]) {
  const std::string h = header(dof) + "\n";
  if (std::fwrite(h.data(), 1, h.size(), file_.stream()) != h.size()) {
    throw std::runtime_error(path + ": write failed");
  }
  thread_ = std::thread([this] { writerLoop(); });
}

TimeseriesWriter::~TimeseriesWriter() { stopThread(); }

void TimeseriesWriter::write(const TimeseriesRow& row) {
  if (finished_) throw std::logic_error("TimeseriesWriter::write() after finish()");
  Chunk& c = chunks_[handed_ % kChunks];  // handed_ changes only on this thread
  c.rows[c.n++] = row;
  ++rows_;
  if (c.n == kChunkRows) handOver();
}

void TimeseriesWriter::handOver() {
  std::unique_lock<std::mutex> lock(mutex_);
  ++handed_;
  cv_.notify_all();
  // the next slot is free once the writer is fewer than kChunks chunks behind
  cv_.wait(lock, [this] { return handed_ - written_ < kChunks; });
  chunks_[handed_ % kChunks].n = 0;
}

void TimeseriesWriter::writerLoop() {
  std::array<char, 2048> line{};
  for (;;) {
    long long k = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [this] { return written_ < handed_ || stop_; });
      if (written_ == handed_) return;  // stopped with nothing left
      k = written_;
    }
    const Chunk& c = chunks_[k % kChunks];
    bool ok = true;
    for (int i = 0; i < c.n; ++i) {
      const std::size_t len = formatRow(c.rows[i], line.data());
      ok = ok && std::fwrite(line.data(), 1, len, file_.stream()) == len;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    write_failed_ = write_failed_ || !ok;
    ++written_;
    cv_.notify_all();
  }
}

void TimeseriesWriter::stopThread() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void TimeseriesWriter::finish() {
  if (finished_) throw std::logic_error("TimeseriesWriter::finish() called twice");
  finished_ = true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (chunks_[handed_ % kChunks].n > 0) ++handed_;  // the partial chunk
  }
  stopThread();  // the thread writes every handed chunk before it stops
  if (write_failed_) throw std::runtime_error(file_.path() + ": write failed");
  file_.commit();
}

}  // namespace rcmsim::run
