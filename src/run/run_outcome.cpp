#include "rcmsim/run/run_outcome.hpp"

namespace rcmsim::run {

std::string RunOutcome::summary() const {
  std::string s;
  for (const std::string& r : reasons) s += (s.empty() ? "" : "; ") + r;
  return s;
}

RunOutcome outcomeOf(const RunMetrics& m) {
  RunOutcome o;
  if (!m.completed) {
    o.code = ExitCode::kAborted;
    o.reasons.push_back(m.abort_reason);
  } else if (!m.expect_failures.empty()) {
    o.code = ExitCode::kExpectFailed;
    for (const std::string& f : m.expect_failures) o.reasons.push_back("expect." + f);
  }
  return o;
}

}  // namespace rcmsim::run
