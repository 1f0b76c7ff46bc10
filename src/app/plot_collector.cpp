#include "rcmsim/app/plot_collector.hpp"

#include <algorithm>

namespace rcmsim::app {

PlotCollector::PlotCollector(long long expected_steps, long long max_samples) {
  stride_ = std::max<long long>(1, (expected_steps + max_samples - 1) / std::max<long long>(1, max_samples));
  const auto n = static_cast<std::size_t>(expected_steps / stride_ + 2);
  t_s.reserve(n);
  rcm_error_m.reserve(n);
  path_error_m.reserve(n);
  p_WT.reserve(n);
}

void PlotCollector::onStep(const run::StepSample& s) {
  const bool insertion = s.control->phase != control::Phase::Approach;
  if (insertion && t_switch_s < 0.0) t_switch_s = s.t_s;
  if (k_++ % stride_ != 0) return;
  t_s.push_back(s.t_s);
  rcm_error_m.push_back(s.control->rcm_error_m);
  // in the approach the second task is the tip-to-incision error |TR| (the paper's Fig. 5a)
  path_error_m.push_back(insertion ? s.path_error_m : s.control->tip_to_incision_m);
  p_WT.push_back(s.control->p_WT);
}

}  // namespace rcmsim::app
