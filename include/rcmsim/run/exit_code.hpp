// The documented exit statuses of the rcmsim command-line program.
#pragma once

namespace rcmsim::run {

/// Exit statuses, documented in README.md and docs/scenario-format.md.
enum class ExitCode : int {
  kOk = 0,            ///< the run completed and every `expect` threshold passed
  kUsage = 1,         ///< bad command line (unknown subcommand or option)
  kBadInput = 2,      ///< bad scenario, model or output setting; nothing was run or written
  kAborted = 3,       ///< the run started but aborted (watchdog, MuJoCo warning, non-finite state)
  kExpectFailed = 4,  ///< the run completed but an `expect` threshold failed
};

/// The integer value of an ExitCode.
constexpr int toInt(ExitCode c) { return static_cast<int>(c); }

}  // namespace rcmsim::run
