// Parameter grids of `rcmsim sweep`: value specs, the product grid, and shards of it.
#pragma once

#include <string>
#include <vector>

namespace rcmsim::app {

/// One swept scenario key and the values it takes, each as the exact text given to the
/// scenario loader (so a CSV row and the run it describes use the same double).
struct SweepAxis {
  std::string key;                  ///< scenario key path, e.g. "control.beta"
  std::vector<std::string> values;  ///< YAML scalars, shortest round-trip form for numbers
};

/// Parses "KEY=SPEC": SPEC is START:STOP:N (N evenly spaced values, both ends included),
/// START:STOP:Nlog (N log-spaced values, START and STOP > 0) or a list A,B,C. Throws
/// std::invalid_argument naming the parameter on a malformed spec.
SweepAxis parseSweepAxis(const std::string& key_equals_spec);

/// The grid: the product of the axes, the last axis varying fastest. Point i's value on axis a
/// is values[index_a(i)].
class SweepGrid {
 public:
  /// Builds the grid; throws std::invalid_argument for no axes, a repeated key or more than
  /// 10^9 points.
  explicit SweepGrid(std::vector<SweepAxis> axes);
  /// Number of grid points.
  long long size() const { return size_; }
  /// The axes.
  const std::vector<SweepAxis>& axes() const { return axes_; }
  /// The value texts of point i (one per axis).
  std::vector<std::string> pointValues(long long i) const;

 private:
  std::vector<SweepAxis> axes_;
  long long size_{1};
};

/// Parses "I/N" (1 <= I <= N) and returns {I, N}; throws std::invalid_argument.
std::pair<long long, long long> parseShard(const std::string& text);

/// The points of shard I of N: every point i with i % N == I - 1 (round robin, so neighbouring
/// grid points, which cost about the same, spread over the shards).
std::vector<long long> shardPoints(long long grid_size, long long shard_index, long long shard_count);

/// The shortest text that parses back to exactly x.
std::string formatDouble(double x);

}  // namespace rcmsim::app
