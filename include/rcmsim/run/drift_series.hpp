// Drift of an error signal over the insertion: least-squares slope and end-over-start RMS ratio.
#pragma once

#include <cstdint>
#include <vector>

namespace rcmsim::run {

/// The drift figures of one signal.
struct Drift {
  std::int64_t samples{0};     ///< samples used
  double slope{0.0};           ///< per s: least-squares slope of the signal against time
  bool has_ratio{false};       ///< false when there were too few samples or a zero start
  double end_over_start{0.0};  ///< 1: RMS of the last tenth / RMS of the first tenth
  double window_s{0.0};        ///< s: length of each of the two windows used
};

/// Streams a sampled signal e(t) in constant memory and gives its drift:
///   slope: the least-squares slope de/dt over every sample (streaming sums);
///   end_over_start: RMS of the last tenth of the samples over RMS of the first tenth.
/// The tenths are taken over blocks of samples: the series is kept as at most kBlocks block sums
/// of squares, and when they are full neighbouring blocks are merged, so a window's edge is
/// exact to one block (under 0.5 % of its length once the series has more than 10 kBlocks
/// samples, exact below that; the last window ends with the last full block). window_s reports the
/// window actually used. Needs at least 10 samples for the ratio. Deterministic; add() never
/// allocates.
class DriftSeries {
 public:
  static constexpr int kBlocks = 4096;
  /// Creates an empty series with samples dt seconds apart (> 0).
  explicit DriftSeries(double dt);
  /// Adds the next sample; non-finite samples are skipped.
  void add(double e);
  /// The drift so far.
  Drift drift() const;

 private:
  double dt_;
  std::int64_t n_{0};
  double s_t_{0.0}, s_e_{0.0}, s_tt_{0.0}, s_te_{0.0};
  std::vector<double> block_sq_;  // sums of squares per block
  std::int64_t block_size_{1};    // samples per full block
  double partial_sq_{0.0};        // the block being filled
  std::int64_t partial_n_{0};
};

}  // namespace rcmsim::run
