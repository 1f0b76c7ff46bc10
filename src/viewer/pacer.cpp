#include "rcmsim/viewer/pacer.hpp"

#include <cmath>
#include <stdexcept>

namespace rcmsim::viewer {

Pacer::Pacer(double period_s) : period_(period_s) {
  if (!(period_s > 0.0) || !std::isfinite(period_s)) throw std::invalid_argument("Pacer: period must be > 0 s");
}

void Pacer::setSpeed(double speed) {
  if (!(speed > 0.0)) throw std::invalid_argument("Pacer: speed must be > 0");
  speed_ = speed;
}

void Pacer::sync(double wall_s, double sim_s) {
  wall0_ = wall_s;
  sim0_ = sim_s;
}

long long Pacer::due(double wall_s, double sim_s) const {
  if (std::isinf(speed_)) return 1LL << 40;
  const double target = sim0_ + speed_ * (wall_s - wall0_);
  // a tiny slack: a step whose time is the target to rounding is due
  const double steps = std::floor((target - sim_s) / period_ + 1e-9);
  return steps > 0.0 ? static_cast<long long>(steps) : 0;
}

bool Pacer::limitLag(double wall_s, double sim_s, double lag_s) {
  if (std::isinf(speed_)) return false;
  const double target = sim0_ + speed_ * (wall_s - wall0_);
  if (target - sim_s <= lag_s) return false;
  sync(wall_s, sim_s + lag_s);
  return true;
}

}  // namespace rcmsim::viewer
