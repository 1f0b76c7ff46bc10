#include "rcmsim/viewer/replay_log.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "rcmsim/run/timeseries_writer.hpp"

namespace rcmsim::viewer {
namespace {

std::vector<std::string> splitHeader(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

int indexOf(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return static_cast<int>(it - names.begin());
}

}  // namespace

ReplayLog::ReplayLog(const std::string& path, int dof) : dof_(dof) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read (a run folder holds timeseries.csv)");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty (no header)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::string expected = run::TimeseriesWriter::header(dof);
  if (line != expected) {
    throw std::runtime_error(path + ": its columns are not those this rcmsim writes for a " +
                             std::to_string(dof) +
                             "-joint arm (a run of another version or arm? re-run it): expected "
                             "header \"" + expected.substr(0, 60) + "...\"");
  }
  const std::vector<std::string> names = splitHeader(expected);
  columns_ = static_cast<int>(names.size());
  c_phase_ = indexOf(names, "phase");
  c_rcm_ = indexOf(names, "rcm_error_m");
  c_path_ = indexOf(names, "path_error_m");
  c_tip_ = indexOf(names, "tip_x_m");
  c_q_ = indexOf(names, "q1_rad");
  c_qd_ = indexOf(names, "qd_cmd1_rad_s");
  c_force_ = indexOf(names, "trocar_force_n");
  c_scale_ = indexOf(names, "speed_scale");
  c_limited_ = indexOf(names, "limited");
  c_status_ = indexOf(names, "status");
  c_trocar_ = indexOf(names, "trocar_x_m");
  c_push_ = indexOf(names, "perturbation_n");

  // rows: every field a number, an empty one NaN (non-finite values are written empty)
  long long line_no = 1;
  std::vector<double> row(static_cast<std::size_t>(columns_));
  long long limited = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    int col = 0;
    const char* p = line.data();
    const char* end = p + line.size();
    for (;;) {
      const char* comma = std::find(p, end, ',');
      if (col < columns_) {
        double v = std::numeric_limits<double>::quiet_NaN();
        if (comma != p) {
          const auto r = std::from_chars(p, comma, v);
          if (r.ec != std::errc() || r.ptr != comma) {
            throw std::runtime_error(path + ": line " + std::to_string(line_no) + ", column " +
                                     names[static_cast<std::size_t>(col)] + ": '" +
                                     std::string(p, comma) + "' is not a number");
          }
        }
        row[static_cast<std::size_t>(col)] = v;
      }
      ++col;
      if (comma == end) break;
      p = comma + 1;
    }
    if (col != columns_) {
      throw std::runtime_error(path + ": line " + std::to_string(line_no) + " has " +
                               std::to_string(col) + " fields, the header " +
                               std::to_string(columns_));
    }
    // the integer columns: a value a writer never wrote is a bad row, not a cast of NaN
    const auto integer = [&](int c, double lo, double hi) {
      const double v = row[static_cast<std::size_t>(c)];
      if (!(v >= lo && v <= hi && v == std::floor(v))) {
        throw std::runtime_error(path + ": line " + std::to_string(line_no) + ", column " +
                                 names[static_cast<std::size_t>(c)] + ": expected an integer " +
                                 std::to_string(static_cast<int>(lo)) + " to " + std::to_string(static_cast<int>(hi)));
      }
    };
    integer(c_phase_, 0, 2);
    integer(c_limited_, 0, 1);
    integer(c_status_, 0, 1000);
    const double t = row[0];
    if (!std::isfinite(t) || (!t_.empty() && !(t > t_.back()))) {
      throw std::runtime_error(path + ": line " + std::to_string(line_no) + ": t_s " + std::to_string(t) +
                               " does not increase");
    }
    t_.push_back(t);
    values_.insert(values_.end(), row.begin(), row.end());
    if (row[static_cast<std::size_t>(c_limited_)] != 0.0) ++limited;
    limited_before_.push_back(limited);
  }
  if (t_.empty()) throw std::runtime_error(path + ": no rows (the run logged nothing)");
}

Eigen::Vector3d ReplayLog::tipOf(long long i) const {
  const double* r = values_.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(columns_);
  return {r[c_tip_], r[c_tip_ + 1], r[c_tip_ + 2]};
}

long long ReplayLog::rowAt(double t_s) const {
  const auto it = std::upper_bound(t_.begin(), t_.end(), t_s);
  return std::max<long long>(0, (it - t_.begin()) - 1);
}

void ReplayLog::at(double t_s, ReplayState& out) const {
  const double t = std::clamp(t_s, t_.front(), t_.back());
  // the row at or before t, and the one after it
  const long long i = rowAt(t);
  const long long j = std::min<long long>(i + 1, rows() - 1);
  const double* a = values_.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(columns_);
  const double* b = values_.data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(columns_);
  const double w = j > i ? (t - t_[static_cast<std::size_t>(i)]) /
                               (t_[static_cast<std::size_t>(j)] - t_[static_cast<std::size_t>(i)])
                         : 0.0;
  const auto lerp = [w](double x, double y) { return w == 0.0 ? x : x + w * (y - x); };
  out.t_s = t;
  out.row_t_s = t_[static_cast<std::size_t>(i)];
  out.row = i;
  out.phase = static_cast<int>(a[c_phase_]);
  out.rcm_error_m = a[c_rcm_];
  out.path_error_m = a[c_path_];
  out.trocar_force_n = a[c_force_];
  out.speed_scale = a[c_scale_];
  out.limited = a[c_limited_] != 0.0;
  out.limited_rows = limited_before_[static_cast<std::size_t>(i)];
  out.perturbation_n = a[c_push_];
  out.p_WT = Eigen::Vector3d(a[c_tip_], a[c_tip_ + 1], a[c_tip_ + 2]);
  if (out.q.size() != dof_) out.q.resize(dof_);
  if (out.qd_cmd.size() != dof_) out.qd_cmd.resize(dof_);
  for (int k = 0; k < dof_; ++k) {
    out.q[k] = lerp(a[c_q_ + k], b[c_q_ + k]);
    out.qd_cmd[k] = a[c_qd_ + k];
  }
  for (int k = 0; k < 5; ++k) out.trocar_q[static_cast<std::size_t>(k)] = lerp(a[c_trocar_ + k], b[c_trocar_ + k]);
}

}  // namespace rcmsim::viewer
