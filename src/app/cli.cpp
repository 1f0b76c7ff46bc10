#include "rcmsim/app/cli.hpp"

#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>

#include "rcmsim/app/arg_parser.hpp"
#include "rcmsim/app/commands.hpp"
#include "rcmsim/app/sweep_plot.hpp"
#include "rcmsim/run/exit_code.hpp"
#include "rcmsim/scenario/scenario_error.hpp"

#ifndef RCMSIM_VERSION
#define RCMSIM_VERSION "unknown"
#endif

namespace rcmsim::app {
namespace {

// every command: its name, its synopsis and description in --help, and its handler; the help,
// `rcmsim COMMAND --help`, the dispatch and the unknown-command message all come from here
struct CommandSpec {
  const char* name;
  const char* synopsis;     // the usage lines
  const char* description;  // what it does, writes and exits with
  int (*handler)(const Args&);
  CommandOptions options;   // what it accepts
};

const CommandSpec kCommands[] = {
    {"run",
     "  rcmsim run SCENARIO.yaml [--out DIR] [--quiet] [--video|--no-video] [--no-plots]\n"
     "                           [--param KEY=VALUE]... [--max-time SECONDS] [--max-steps N]\n"
     "                           [--max-csv-bytes N]\n",
     "      Runs a scenario. Writes DIR/metrics.json, DIR/timeseries.csv, DIR/errors.png,\n"
     "      DIR/path.png and, with --video (or output.video: true; --no-video overrides it),\n"
     "      DIR/video.mp4.\n"
     "      DIR defaults to runs/<scenario name>/. --max-time stops the run early (s). A run of\n"
     "      more than 10^8 control steps is refused unless --max-steps N allows it, and one whose\n"
     "      timeseries.csv would exceed about 2 GB unless --max-csv-bytes N allows it. Ctrl-C\n"
     "      (SIGINT) or SIGTERM ends the run at the next step with every output closed (exit 130 /\n"
     "      143). --quiet prints one line (how it ended, RCM max, path RMS, DIR) instead of the\n"
     "      summary, and no progress bar; warnings and errors still go to stderr.\n",
     runCommand,
     {{"--quiet", "--video", "--no-plots", "--no-video"}, {"--out", "--max-time", "--max-steps", "--max-csv-bytes", "--model-dir"}, {"--param"}, {"--model-dir"}}},
    {"view",
     "  rcmsim view SCENARIO.yaml [--param KEY=VALUE]... [--speed X|max] [--out DIR] [--paused]\n"
     "                            [--max-time SECONDS] [--size WxH] [--close-at-end] [--no-plots]\n"
     "  rcmsim view RUN_DIR [--at SECONDS] [--speed X|max] [--paused] [--size WxH] [--close-at-end]\n"
     "                      [--video-frame]\n",
     "      Opens a window (docs/viewer.md). On a scenario: runs it live, paced to real time times\n"
     "      --speed (max: as fast as it steps); space pauses, right arrow steps one period, backspace\n"
     "      restarts, double-click selects a body and ctrl+drag pushes it, t shows the trocar frame,\n"
     "      h lists every key. The run writes its outputs as `run` does (no video) to DIR (default\n"
     "      runs/<name>/); closing the window ends it there, outputs marked `abort_reason: closed`\n"
     "      (exit 3). On a run folder (scenario.yaml, timeseries.csv): replays it, nothing\n"
     "      simulated; arrows and the time bar seek, --at starts paused at that instant,\n"
     "      --video-frame draws the frame that `render --at` draws. s writes a screenshot PNG into\n"
     "      DIR (or RUN_DIR). Without a display it exits 1: use X forwarding (ssh -X), xvfb-run,\n"
     "      or `run --video`. Needs rcmsim-view, built beside rcmsim when libglfw3-dev is installed.\n",
     viewCommand,
     {{"--paused", "--close-at-end", "--video-frame", "--no-plots"}, {"--out", "--speed", "--max-time", "--size", "--at", "--model-dir"}, {"--param"}, {"--model-dir"}}},
    {"validate",
     "  rcmsim validate SCENARIO.yaml [--param KEY=VALUE]... [--max-steps N]\n",
     "      Checks a scenario (keys, types, ranges, path, joint limits, reach) without running it.\n",
     validateCommand,
     {{}, {"--max-steps", "--model-dir"}, {"--param"}, {"--model-dir"}}},
    {"render",
     "  rcmsim render SCENARIO.yaml --at SECONDS --out FRAME.png [--param KEY=VALUE]...\n",
     "      Runs the scenario up to sim time SECONDS and renders that one frame.\n",
     renderCommand,
     {{}, {"--at", "--out", "--model-dir"}, {"--param"}, {"--model-dir"}}},
    {"sweep",
     "  rcmsim sweep SCENARIO.yaml --param KEY=SPEC... --out DIR [--jobs N] [--shard I/N]\n"
     "                             [--set KEY=VALUE]... [--quiet] [--no-plots] [--resume DIR]\n",
     "      Runs a parameter grid; SPEC is START:STOP:N, START:STOP:Nlog or A,B,C. Writes\n"
     "      DIR/sweep.csv; with exactly 2 axes (and no --shard) also DIR/heatmap_path_error_std_m.png\n"
     "      and DIR/heatmap_rcm_error_max_m.png (errors in um). Point i runs in shard (i mod N)+1.\n"
     "      Exits 4 when any point failed, naming the first. Interrupted (exit 130 / 143), it keeps\n"
     "      the finished rows in DIR/sweep.partial.csv; the same command with --resume DIR runs\n"
     "      only the missing points.\n",
     sweepCommand,
     {{"--quiet", "--no-plots"}, {"--out", "--jobs", "--shard", "--resume", "--model-dir"}, {"--param", "--set"}, {"--model-dir"}}},
    {"sweep-merge",
     "  rcmsim sweep-merge --out FILE.csv SHARD.csv|SHARD_DIR...\n",
     "      Joins the CSVs of sweep shards (or their --out folders) into the file a single sweep\n"
     "      would have written.\n",
     sweepMergeCommand,
     {{}, {"--out"}, {}, {}}},
    {"sweep-plot",
     "  rcmsim sweep-plot SWEEP.csv --metric COLUMN --out FILE.png [--x KEY --y KEY] [--log|--linear]\n"
     "                              [--width PX --height PX]\n",
     "      Draws one sweep.csv column as a heatmap over two swept keys (default: the two axes);\n"
     "      *_m columns in um, failed points grey, log colours when values span >= 100x.\n",
     sweepPlotCommand,
     {{"--log", "--linear"}, {"--metric", "--x", "--y", "--out", "--width", "--height"}, {}, {}}},
    {"compare",
     "  rcmsim compare SCENARIO.yaml --out DIR [--methods M1,M2,...] [--param KEY=VALUE]...\n"
     "                                [--jobs N] [--max-time SECONDS] [--no-plots] [--no-expect] [--quiet]\n"
     "                                [--max-csv-bytes N]\n",
     "      Runs the scenario once per controller method (default: task_priority,augmented_jacobian,\n"
     "      weighted; docs/controllers.md), in parallel. Writes DIR/<method>/ (as `run` does),\n"
     "      DIR/compare.csv (one row per method: metrics and exit status), DIR/compare.md (the same\n"
     "      as a table) and DIR/compare_errors.png (RCM and path errors of every method over the\n"
     "      insertion). --no-expect skips the scenario's `expect` thresholds (they are usually set\n"
     "      for one method). Exits 4 when any method's run failed (aborted or missed an `expect`),\n"
     "      naming the first. Each method's timeseries.csv has run's budget (--max-csv-bytes).\n",
     compareCommand,
     {{"--quiet", "--no-plots", "--no-expect"}, {"--out", "--methods", "--jobs", "--max-time", "--max-csv-bytes", "--model-dir"}, {"--param"}, {"--model-dir"}}},
    {"test",
     "  rcmsim test PATH... [--baseline DIR] [--tolerance 0.1] [--junit FILE.xml] [--out DIR]\n"
     "                      [--jobs N] [--max-csv-bytes N]\n",
     "      Runs the files, and every scenario in the folders (*.yaml, *.yml), as a suite: a case\n"
     "      passes when its run completes, meets its `expect` and, with --baseline, none of RCM\n"
     "      max/RMS, path RMS, RCM drift slope/ratio, force max grew beyond the tolerance over\n"
     "      DIR/<name>/metrics.json. Prints a table; --junit writes a JUnit XML report. Outputs go to\n"
     "      --out (default runs/test/<name>/). Exit 0 when every case passed, else the worst case's.\n"
     "      A case whose timeseries.csv would exceed about 2 GB is bad input before it runs, unless\n"
     "      --max-csv-bytes N allows it (as for run).\n",
     testCommand,
     {{}, {"--jobs", "--junit", "--baseline", "--tolerance", "--out", "--max-csv-bytes", "--model-dir"}, {}, {"--model-dir"}}},
    {"baseline",
     "  rcmsim baseline PATH... --out DIR [--jobs N] [--allow-incomplete]\n",
     "      Runs the scenarios and stores their metrics as DIR/<name>/metrics.json for test --baseline,\n"
     "      with DIR/<name>/baseline.json (the scenario's name, mode and file hash, which test\n"
     "      checks). A case that never reached the insertion is not stored (its statistics are\n"
     "      null) unless --allow-incomplete.\n",
     baselineCommand,
     {{"--allow-incomplete"}, {"--jobs", "--out", "--model-dir"}, {}, {"--model-dir"}}},
    {"info",
     "  rcmsim info [SCENARIO.yaml] [--param KEY=VALUE]... [--world] | info --settings\n",
     "      Prints the scenario's arm: the chain from base to tip link (joints, types, limits,\n"
     "      servo gains), the tool mount, the reach and the start configuration (robot.initial_q,\n"
     "      or the one auto found), and the URDF's warnings; --world adds the world summary.\n"
     "      Without SCENARIO: a summary of the default simulated world. --settings prints the\n"
     "      table of the settings declared once (key, unit, default, range, meaning) as markdown.\n",
     infoCommand,
     {{"--world", "--settings"}, {"--model-dir"}, {"--param"}, {"--model-dir"}}},
    {"export-mjcf",
     "  rcmsim export-mjcf SCENARIO.yaml --out WORLD.xml [--param KEY=VALUE]...\n",
     "      Writes the MuJoCo world the scenario runs (arm generated from robot.urdf, scene, trocar)\n"
     "      as one MJCF file with meshes by absolute path, checked to compile first.\n",
     exportMjcfCommand,
     {{}, {"--out", "--model-dir"}, {"--param"}, {"--model-dir"}}},
};

const char* kHelpHead = "rcmsim: simulation testbed for remote-centre-of-motion (RCM) control.\n\nUsage:\n";
const char* kHelpTail = "  rcmsim --help | --version | COMMAND --help\n\n";
const char* kExitStatus =
     "Exit status:\n"
     "  0 success (and every `expect` threshold passed)\n"
     "  1 bad command line (unknown option, a malformed --param, SPEC, --shard or --max-time)\n"
     "  2 bad input (scenario, model, output settings, an input file that is not a regular file or is\n"
     "    over 64 MiB, a run over its step budget or a video over its size): nothing was written\n"
     "  3 the run aborted (watchdog, MuJoCo warning, non-finite state, a video encoder that failed):\n"
     "    partial outputs, marked incomplete\n"
     "  4 the run completed but an `expect` threshold failed (sweep, compare, test: a point, method or\n"
     "    case failed)\n"
     "  130, 143 interrupted by SIGINT, SIGTERM: the outputs so far, closed, marked incomplete\n"
     "\n"
     "Units are SI throughout (m, rad, s, N). Documentation: README.md and docs/ in the source tree.\n";

std::string helpText() {
  std::string h = kHelpHead;
  for (const CommandSpec& c : kCommands) h += std::string(c.synopsis) + c.description;
  return h + kHelpTail + kExitStatus;
}

std::string commandHelp(const CommandSpec& c) {
  return std::string("Usage:\n") + c.synopsis + c.description + "\n" + kExitStatus;
}

const CommandSpec* findCommand(const std::string& name) {
  for (const CommandSpec& c : kCommands) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

std::string commandList() {
  std::string list;
  const std::size_t n = sizeof kCommands / sizeof kCommands[0];
  for (std::size_t i = 0; i < n; ++i) {
    list += (i == 0 ? "" : (i + 1 == n ? " or " : ", "));
    list += kCommands[i].name;
  }
  return list;
}

}  // namespace

std::vector<std::string> commandNames() {
  std::vector<std::string> names;
  for (const CommandSpec& c : kCommands) names.emplace_back(c.name);
  return names;
}

const CommandOptions& commandOptions(const std::string& command) {
  const CommandSpec* c = findCommand(command);
  if (c == nullptr) throw std::logic_error("no command '" + command + "' in the table");
  return c->options;
}

std::string commandHelpText(const std::string& command) {
  const CommandSpec* c = findCommand(command);
  if (c == nullptr) throw std::logic_error("no command '" + command + "' in the table");
  return std::string(c->synopsis) + c->description;
}

ParsedArgs parseCommandArgs(const std::string& command, const Args& args) {
  const CommandOptions& o = commandOptions(command);
  return ParsedArgs::parse(args, o.flags, o.valued, o.repeatable);
}

void printError(const std::string& message) {
  std::fprintf(stderr, "rcmsim: error: %s\n", message.c_str());
}

int failBeforeRun(const std::exception& e) {
  printError(e.what());
  // a malformed --param (no '=') is a bad command line; a bad value in it is bad input
  const auto* se = dynamic_cast<const scenario::ScenarioError*>(&e);
  const bool usage = dynamic_cast<const UsageError*>(&e) || (se && se->file() == "--param");
  return usage ? run::toInt(run::ExitCode::kUsage) : run::toInt(run::ExitCode::kBadInput);
}

int runCommandLine(int argc, char** argv) {
  try {
    if (argc < 2) {
      std::fputs(helpText().c_str(), stderr);
      return run::toInt(run::ExitCode::kUsage);
    }
    const std::string cmd = argv[1];
    Args args(argv + 2, argv + argc);
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      std::fputs(helpText().c_str(), stdout);
      return 0;
    }
    if (cmd == "--version") {
      std::printf("rcmsim %s\n", RCMSIM_VERSION);
      return 0;
    }
    const CommandSpec* c = findCommand(cmd);
    if (c == nullptr) {
      printError("unknown command '" + cmd + "' (expected " + commandList() + "; see --help)");
      return run::toInt(run::ExitCode::kUsage);
    }
    for (const auto& a : args) {
      if (a == "--help" || a == "-h") {
        std::fputs(commandHelp(*c).c_str(), stdout);
        return 0;
      }
    }
    return c->handler(args);
  } catch (const std::exception& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kAborted);
  }
}

}  // namespace rcmsim::app
