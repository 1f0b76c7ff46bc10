#include "rcmsim/run/timeseries_writer.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace rcmsim::run {

std::string TimeseriesWriter::header() {
  std::string h =
      "t_s,phase,rcm_error_m,path_error_m,alignment_error,tip_to_incision_m,path_progress,"
      "tip_x_m,tip_y_m,tip_z_m";
  for (int i = 1; i <= control::kArmDof; ++i) h += ",q" + std::to_string(i) + "_rad";
  for (int i = 1; i <= control::kArmDof; ++i) h += ",qd_cmd" + std::to_string(i) + "_rad_s";
  h += ",trocar_force_n,trocar_displacement_m,status";
  return h;
}

TimeseriesWriter::TimeseriesWriter(const std::string& path) : file_(path) {
  const std::string h = header() + "\n";
  if (std::fwrite(h.data(), 1, h.size(), file_.stream()) != h.size()) {
    throw std::runtime_error(path + ": write failed");
  }
}

void TimeseriesWriter::put(double x) {
  if (len_ > 0) buf_[len_++] = ',';
  if (!std::isfinite(x)) {
    // empty field: CSV readers (pandas, numpy.genfromtxt) read it as missing
    return;
  }
  auto res = std::to_chars(buf_.data() + len_, buf_.data() + buf_.size(), x);
  len_ = static_cast<std::size_t>(res.ptr - buf_.data());
}

void TimeseriesWriter::put(int x) {
  if (len_ > 0) buf_[len_++] = ',';
  auto res = std::to_chars(buf_.data() + len_, buf_.data() + buf_.size(), x);
  len_ = static_cast<std::size_t>(res.ptr - buf_.data());
}

void TimeseriesWriter::write(const TimeseriesRow& r) {
  len_ = 0;
  put(r.t_s);
  put(r.phase);
  put(r.rcm_error_m);
  put(r.path_error_m);
  put(r.alignment_error);
  put(r.tip_to_incision_m);
  put(r.path_progress);
  for (int i = 0; i < 3; ++i) put(r.p_WT[i]);
  for (int i = 0; i < control::kArmDof; ++i) put(r.q_rad[i]);
  for (int i = 0; i < control::kArmDof; ++i) put(r.qd_cmd_rad_s[i]);
  put(r.trocar_force_n);
  put(r.trocar_displacement_m);
  put(r.status);
  buf_[len_++] = '\n';
  std::fwrite(buf_.data(), 1, len_, file_.stream());
  ++rows_;
}

void TimeseriesWriter::finish() { file_.commit(); }

}  // namespace rcmsim::run
