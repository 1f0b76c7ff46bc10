// The subcommands of the rcmsim command line, one function each.
#pragma once

#include <exception>
#include <set>
#include <string>
#include <vector>

#include "rcmsim/app/arg_parser.hpp"

namespace rcmsim::app {

/// Arguments after the subcommand name.
using Args = std::vector<std::string>;

/// The options a command accepts, declared once, in the command table (cli.cpp), beside the
/// help text that documents them (a test checks that the two agree).
struct CommandOptions {
  std::set<std::string> flags;       ///< e.g. --quiet
  std::set<std::string> valued;      ///< e.g. --out DIR
  std::set<std::string> repeatable;  ///< e.g. --param KEY=VALUE, given any number of times
  std::set<std::string> hidden;      ///< accepted but not in --help (tests, developers)
};

/// The names of every command, in the table's order.
std::vector<std::string> commandNames();
/// The options of `command`; std::logic_error for a name that is not in the table.
const CommandOptions& commandOptions(const std::string& command);
/// `command`'s help: its synopsis and description.
std::string commandHelpText(const std::string& command);
/// Parses a command's arguments against its options (throws UsageError).
ParsedArgs parseCommandArgs(const std::string& command, const Args& args);

/// `rcmsim run SCENARIO [options]`: runs a scenario and writes its outputs. Returns the exit status.
int runCommand(const Args& args);
/// `rcmsim view SCENARIO|RUN_DIR [options]`: the live viewer or a replay, in the rcmsim-view
/// executable beside this one (which links GLFW); this checks the arguments and starts it.
int viewCommand(const Args& args);
/// `rcmsim validate SCENARIO [--param K=V]...`: checks a scenario without running it.
int validateCommand(const Args& args);
/// `rcmsim render SCENARIO --at T --out FILE.png`: one frame at sim time T.
int renderCommand(const Args& args);
/// `rcmsim info [SCENARIO] [--world]`: the scenario's arm (chain, limits, tip link, mount,
/// reach, start), or without SCENARIO a summary of the default world.
int infoCommand(const Args& args);
/// `rcmsim export-mjcf SCENARIO --out FILE.xml`: the generated world, loadable by MuJoCo.
int exportMjcfCommand(const Args& args);
/// `rcmsim sweep SCENARIO --param KEY=SPEC ... --out DIR`: a parameter grid.
int sweepCommand(const Args& args);
/// `rcmsim sweep-merge --out FILE SHARD.csv...`: joins shard CSVs.
int sweepMergeCommand(const Args& args);
/// `rcmsim sweep-plot SWEEP.csv --metric COLUMN --out FILE.png`: a heatmap of two swept keys.
int sweepPlotCommand(const Args& args);

/// `rcmsim compare SCENARIO --out DIR [--methods A,B] ...`: one scenario under several
/// controller methods, side by side.
int compareCommand(const Args& args);

/// `rcmsim test PATH... [--baseline DIR] [--junit FILE] ...`: scenarios as a regression suite.
int testCommand(const Args& args);
/// `rcmsim baseline PATH... --out DIR`: stores the metrics that `test --baseline` compares with.
int baselineCommand(const Args& args);
/// Prints "rcmsim: error: <message>" on stderr (one line).
void printError(const std::string& message);

/// Reports an error caught before a run started and returns its exit status: 1 for a bad
/// command line (UsageError), 2 for any other bad input.
int failBeforeRun(const std::exception& e);

}  // namespace rcmsim::app
