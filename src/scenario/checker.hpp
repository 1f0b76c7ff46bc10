// Private: range checks of a loaded scenario that name the key, the value and the expectation.
#pragma once

#include <cmath>
#include <string>

#include "message_format.hpp"
#include "rcmsim/scenario/scenario.hpp"
#include "rcmsim/scenario/scenario_error.hpp"

namespace rcmsim::scenario::detail {

/// Throws ScenarioError(source, key, "<value> must be ...") with the --param note.
class Checker {
 public:
  explicit Checker(const Scenario& s) : s_(s) {}

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw ScenarioError(s_.source, key, message + overrideNote(s_.overrides, key));
  }
  void finite(const std::string& key, double v, const std::string& unit) const {
    if (!std::isfinite(v)) fail(key, formatNumber(v) + " must be a finite number (" + unit + ")");
  }
  void positive(const std::string& key, double v, const std::string& unit) const {
    finite(key, v, unit);
    if (!(v > 0.0)) fail(key, formatNumber(v) + " must be > 0" + spaced(unit));
  }
  void nonNegative(const std::string& key, double v, const std::string& unit) const {
    finite(key, v, unit);
    if (!(v >= 0.0)) fail(key, formatNumber(v) + " must be >= 0" + spaced(unit));
  }
  void negative(const std::string& key, double v, const std::string& unit) const {
    finite(key, v, unit);
    if (!(v < 0.0)) fail(key, formatNumber(v) + " must be < 0" + spaced(unit));
  }
  void atMost(const std::string& key, double v, double hi, const std::string& unit) const {
    if (v > hi) fail(key, formatNumber(v) + " must be <= " + formatNumber(hi) + spaced(unit));
  }
  void inRange(const std::string& key, double v, double lo, double hi,
               const std::string& unit) const {
    finite(key, v, unit);
    if (!(v >= lo && v <= hi)) {
      fail(key, formatNumber(v) + " must be in [" + formatNumber(lo) + ", " + formatNumber(hi) +
                    "]" + spaced(unit));
    }
  }
  void inOpenClosed(const std::string& key, double v, double lo, double hi,
                    const std::string& unit) const {
    finite(key, v, unit);
    if (!(v > lo && v <= hi)) {
      fail(key, formatNumber(v) + " must be in (" + formatNumber(lo) + ", " + formatNumber(hi) +
                    "]" + spaced(unit));
    }
  }
  void finiteVector(const std::string& key, const Eigen::Vector3d& v,
                    const std::string& unit) const {
    for (int i = 0; i < 3; ++i) finite(key + "[" + std::to_string(i) + "]", v[i], unit);
  }
  // the explicit Euler step of e' = -k e is stable (and not oscillating past dead-beat twice) for
  // k * period <= 2
  void eulerStable(const std::string& key, double gain, double period) const {
    if (std::abs(gain) * period > 2.0 + 1e-12) {
      fail(key, formatNumber(gain) + " 1/s with control.period " + formatNumber(period) +
                    " s gives |gain|*period = " + formatNumber(std::abs(gain) * period) +
                    ", must be <= 2 (the discrete loop diverges)");
    }
  }
  void evenPixels(const std::string& key, int v) const {
    if (v < 16 || v > 4096 || v % 2 != 0) {
      fail(key, std::to_string(v) + " must be an even number of px in [16, 4096]");
    }
  }
  const Scenario& scenario() const { return s_; }

 private:
  static std::string spaced(const std::string& unit) { return unit.empty() ? "" : " " + unit; }
  const Scenario& s_;
};

}  // namespace rcmsim::scenario::detail
