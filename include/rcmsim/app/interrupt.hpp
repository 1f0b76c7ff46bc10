// SIGINT and SIGTERM as a request to stop: the run ends at its next step and writes what it has.
#pragma once

#include <atomic>

namespace rcmsim::app {

/// Installs handlers for SIGINT and SIGTERM that record the signal (a lock-free atomic, the only
/// thing the handler touches) instead of killing the process, and clears the signal recorded
/// before. Every command that runs scenarios (run, sweep, compare, test, baseline) calls it as
/// its first instruction, so that a signal during its start-up is honoured too.
void installInterruptHandlers();
/// The flag a run polls once per control step (run::RunOptions::stop): 0, or the signal number.
const std::atomic<int>* interruptFlag();
/// The signal received (SIGINT, SIGTERM), or 0.
int interruptSignal();
/// The exit status for an interrupted command: 128 + the signal (130 for SIGINT, 143 for
/// SIGTERM), the shell's convention.
int interruptExitCode();
/// True once SIGINT or SIGTERM arrived.
bool interrupted();

}  // namespace rcmsim::app
