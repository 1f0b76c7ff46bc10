// What a run's metrics mean for the one who ran it: the exit status and the reasons, one rule
// for every command (run, compare, test, baseline, sweep, Python).
#pragma once

#include <string>
#include <vector>

#include "rcmsim/run/exit_code.hpp"
#include "rcmsim/run/run_metrics.hpp"

namespace rcmsim::run {

/// A finished run's verdict.
struct RunOutcome {
  ExitCode code{ExitCode::kOk};      ///< kOk, kAborted (it did not complete) or kExpectFailed
  std::vector<std::string> reasons;  ///< the abort reason, or "expect.<failure>" per threshold
  /// The reasons joined with "; " (empty for kOk).
  std::string summary() const;
};

/// The verdict of `m`: aborted when it did not complete (the abort reason; an interrupt is an
/// abort too), else expect failed when a threshold failed (each as "expect.<key> ..."), else ok.
RunOutcome outcomeOf(const RunMetrics& m);

/// outcomeOf(m).code as the process's exit status.
inline int exitCodeOf(const RunMetrics& m) { return toInt(outcomeOf(m).code); }

}  // namespace rcmsim::run
