#include "rcmsim/render/overlay_state.hpp"

#include <cmath>
#include <cstdio>

namespace rcmsim::render {

void formatLengthUm(double length_m, char* buf, int buf_size) {
  if (buf == nullptr || buf_size <= 0) return;
  if (!std::isfinite(length_m)) {
    std::snprintf(buf, static_cast<std::size_t>(buf_size), "n/a");
  } else if (std::abs(length_m) < 1e-3) {
    std::snprintf(buf, static_cast<std::size_t>(buf_size), "%.1f um", length_m * 1e6);
  } else {
    std::snprintf(buf, static_cast<std::size_t>(buf_size), "%.3f mm", length_m * 1e3);
  }
}

}  // namespace rcmsim::render
