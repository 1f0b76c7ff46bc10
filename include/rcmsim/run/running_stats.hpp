// Streaming statistics of a scalar signal: count, mean, standard deviation, RMS, max.
#pragma once

#include <cstdint>

namespace rcmsim::run {

/// Accumulates a scalar sample by sample in O(1) memory (Welford's update for the variance),
/// so a run of any length keeps constant memory. Non-finite samples are counted separately
/// and never enter the statistics.
class RunningStats {
 public:
  /// Adds one sample.
  void add(double x);
  /// Number of finite samples added.
  std::int64_t count() const { return n_; }
  /// Number of non-finite samples rejected.
  std::int64_t nonFiniteCount() const { return n_bad_; }
  /// Mean of the samples (0 when empty).
  double mean() const { return n_ > 0 ? mean_ : 0.0; }
  /// Population standard deviation (0 when fewer than 2 samples).
  double stddev() const;
  /// Root mean square (0 when empty).
  double rms() const;
  /// Largest sample (0 when empty).
  double max() const { return n_ > 0 ? max_ : 0.0; }

 private:
  std::int64_t n_{0};
  std::int64_t n_bad_{0};
  double mean_{0.0};
  double m2_{0.0};
  double sum_sq_{0.0};
  double max_{0.0};
};

}  // namespace rcmsim::run
