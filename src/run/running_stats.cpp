#include "rcmsim/run/running_stats.hpp"

#include <cmath>

namespace rcmsim::run {

void RunningStats::add(double x) {
  if (!std::isfinite(x)) {
    ++n_bad_;
    return;
  }
  ++n_;
  const double delta = x - mean_;
  mean_ += delta / static_cast<double>(n_);
  m2_ += delta * (x - mean_);
  sum_sq_ += x * x;
  if (n_ == 1 || x > max_) max_ = x;
}

double RunningStats::stddev() const {
  if (n_ < 2) return 0.0;
  return std::sqrt(std::max(0.0, m2_ / static_cast<double>(n_)));
}

double RunningStats::rms() const {
  if (n_ == 0) return 0.0;
  return std::sqrt(sum_sq_ / static_cast<double>(n_));
}

}  // namespace rcmsim::run
