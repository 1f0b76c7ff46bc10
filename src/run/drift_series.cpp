#include "rcmsim/run/drift_series.hpp"

#include <cmath>
#include <stdexcept>

namespace rcmsim::run {

DriftSeries::DriftSeries(double dt) : dt_(dt) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw std::invalid_argument("drift series: dt must be > 0 s");
  block_sq_.reserve(kBlocks);
}

void DriftSeries::add(double e) {
  if (!std::isfinite(e)) return;
  const double t = static_cast<double>(n_) * dt_;
  ++n_;
  s_t_ += t;
  s_e_ += e;
  s_tt_ += t * t;
  s_te_ += t * e;
  partial_sq_ += e * e;
  if (++partial_n_ < block_size_) return;
  if (static_cast<int>(block_sq_.size()) == kBlocks) {
    // full: merge neighbouring blocks in place, doubling the block size
    for (int i = 0; i < kBlocks / 2; ++i) block_sq_[i] = block_sq_[2 * i] + block_sq_[2 * i + 1];
    block_sq_.resize(kBlocks / 2);
    block_size_ *= 2;
    // the block just filled is half of a new one
    if (partial_n_ < block_size_) return;
  }
  block_sq_.push_back(partial_sq_);
  partial_sq_ = 0.0;
  partial_n_ = 0;
}

Drift DriftSeries::drift() const {
  Drift d;
  d.samples = n_;
  const double n = static_cast<double>(n_);
  const double den = n * s_tt_ - s_t_ * s_t_;
  if (n_ >= 2 && den > 0.0) d.slope = (n * s_te_ - s_t_ * s_e_) / den;
  // the windows: a tenth of the samples, in whole blocks
  const std::int64_t full = static_cast<std::int64_t>(block_sq_.size());
  const std::int64_t tenth = n_ / 10;
  if (n_ < 10 || tenth < block_size_) return d;
  const std::int64_t w_blocks = tenth / block_size_;
  double first = 0.0;
  for (std::int64_t i = 0; i < w_blocks; ++i) first += block_sq_[i];
  // the last window: as many whole blocks, ending with the last full one
  double last = 0.0;
  for (std::int64_t i = full - w_blocks; i < full; ++i) last += block_sq_[i];
  const std::int64_t first_n = w_blocks * block_size_;
  const std::int64_t last_n = first_n;
  const double rms_first = std::sqrt(first / static_cast<double>(first_n));
  const double rms_last = std::sqrt(last / static_cast<double>(last_n));
  d.window_s = static_cast<double>(first_n) * dt_;
  if (rms_first > 0.0) {
    d.has_ratio = true;
    d.end_over_start = rms_last / rms_first;
  }
  return d;
}

}  // namespace rcmsim::run
