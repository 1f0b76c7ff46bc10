// Seeded white Gaussian noise for the simulated sensors.
#pragma once

#include <cstdint>
#include <random>

namespace rcmsim::run {

/// One independent stream of N(0, std^2) draws per sensor, from the scenario's `seed` and the
/// stream's number: the same seed and binary give the same draws, to the bit, and turning one
/// sensor's noise on does not change another's. Draws allocate nothing.
class SensorNoise {
 public:
  /// The streams of this run's sensors.
  enum Stream : std::uint32_t { kJoints = 1, kTrocar = 2, kWristForce = 3 };

  SensorNoise(std::uint64_t seed, Stream stream) {
    std::seed_seq seq{static_cast<std::uint32_t>(seed & 0xffffffffu),
                      static_cast<std::uint32_t>(seed >> 32), static_cast<std::uint32_t>(stream)};
    engine_.seed(seq);
  }
  /// One draw of N(0, std^2); std = 0 gives 0 and draws nothing.
  double draw(double std_dev) {
    if (std_dev == 0.0) return 0.0;
    return std_dev * unit_(engine_);
  }

 private:
  std::mt19937_64 engine_;
  std::normal_distribution<double> unit_{0.0, 1.0};
};

}  // namespace rcmsim::run
