// The rcmsim command line: run, validate, render, info, sweep, sweep-merge.
#pragma once

namespace rcmsim::app {

/// Runs the rcmsim command line with the given arguments and returns the process exit status
/// (see run::ExitCode). Never throws: every error becomes one line on stderr.
int runCommandLine(int argc, char** argv);

}  // namespace rcmsim::app
