// The viewer's wall clock (s, monotonic). Private to rcmsim-view.
#pragma once

#include <chrono>

namespace rcmsim::viewer {

/// s since an arbitrary start, steady.
inline double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace rcmsim::viewer
