// Harsh inputs and interrupts (issue 14): each is refused or ended cleanly, with its exit code.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_test_util.hpp"

namespace rcmsim::testing {
namespace {

const std::string kScenarios = RCMSIM_SCENARIO_DIR "/";

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

TEST(CliHardening, ADeviceStreamIsNotReadAsAPathOrAScenario) {
  ScratchDir tmp("hard_device");
  writeText(tmp / "dev.yaml", "path:\n  type: csv\n  file: /dev/zero\n");
  const CommandResult a = rcmsim("run '" + (tmp / "dev.yaml") + "' --out '" + (tmp / "o") + "'", tmp);
  EXPECT_EQ(a.status, 2) << a.err;
  EXPECT_NE(a.err.find("path.file: '/dev/zero' is a device, pipe or socket, not a regular file"),
            std::string::npos) << a.err;
  EXPECT_EQ(lineCount(a.err), 1);
  EXPECT_FALSE(std::filesystem::exists(tmp / "o"));
  const CommandResult b = rcmsim("validate /dev/zero", tmp);
  EXPECT_EQ(b.status, 2);
  EXPECT_NE(b.err.find("/dev/zero: cannot read the scenario file: it is a device"), std::string::npos) << b.err;
}

// docs/hardening.md: a pipe or a folder is refused as an input too, by every reader (the
// scenario, its path CSV, its URDF), in one line naming it, without blocking on the pipe
TEST(CliHardening, APipeOrAFolderIsRefusedAsAnInputWithoutBlocking) {
  ScratchDir tmp("hard_pipe");
  const std::string fifo = tmp / "fifo";
  ASSERT_EQ(runShell("mkfifo '" + fifo + "'", tmp).status, 0);
  std::filesystem::create_directories(tmp / "folder.csv");
  struct Case {
    std::string yaml, expected;
  };
  const std::vector<Case> cases = {
      {"path:\n  type: csv\n  file: '" + fifo + "'\n", "path.file: '" + fifo + "' is a device, pipe or socket"},
      {"path:\n  type: csv\n  file: folder.csv\n", "is a folder, not a file"},
      {"robot:\n  urdf: '" + fifo + "'\npath:\n  points: [[0, 0, 0], [0, 0, -0.01]]\n", "is a device, pipe or socket"},
      {"robot:\n  urdf: /dev/zero\npath:\n  points: [[0, 0, 0], [0, 0, -0.01]]\n", "is a device, pipe or socket"},
  };
  int k = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.yaml);
    const std::string yaml = tmp / ("in" + std::to_string(k++) + ".yaml");
    writeText(yaml, "name: t\n" + c.yaml);
    // `timeout` turns a read that blocks on the pipe into a failure instead of a hung test
    const CommandResult r = runShell("timeout 20 '" + std::string(RCMSIM_BINARY) + "' validate '" + yaml + "'", tmp);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
  }
  // the scenario itself
  const CommandResult p = runShell("timeout 20 '" + std::string(RCMSIM_BINARY) + "' validate '" + fifo + "'", tmp);
  EXPECT_EQ(p.status, 2) << p.err;
  EXPECT_EQ(lineCount(p.err), 1) << p.err;
  const CommandResult d = rcmsim("validate '" + (tmp / "folder.csv") + "'", tmp);
  EXPECT_EQ(d.status, 2) << d.err;
  EXPECT_NE(d.err.find("is a folder, not a file"), std::string::npos) << d.err;
}

TEST(CliHardening, AFileOverTheInputCapIsRefusedBeforeItIsRead) {
  ScratchDir tmp("hard_big");
  {
    std::ofstream(tmp / "big.csv") << "0,0,0\n";
  }
  std::filesystem::resize_file(tmp / "big.csv", 65ull * 1024 * 1024);  // sparse: no disk used
  writeText(tmp / "big.yaml", "path:\n  type: csv\n  file: big.csv\n");
  const CommandResult r = rcmsim("validate '" + (tmp / "big.yaml") + "'", tmp);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("is 68157440 bytes, over the cap of 64 MiB on input files"), std::string::npos) << r.err;
}

TEST(CliHardening, AStepBudgetRefusesARunThatWouldNotEnd) {
  ScratchDir tmp("hard_steps");
  const CommandResult r = runShipped(
      "default.yaml", "--param control.period=1e-9 --param physics.timestep=1e-9 --param duration=3600",
      tmp / "o", tmp);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("duration: 3600 s at control.period 1e-09 s is 3.6e+12 control steps, over the budget of 100000000"),
            std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "o"));
  // --max-steps sets the budget: too small refuses the default run, large enough lets it run
  const CommandResult small = runShipped("default.yaml", "--quiet --no-plots --max-steps 1000", tmp / "s", tmp);
  EXPECT_EQ(small.status, 2);
  EXPECT_NE(small.err.find("over the budget of 1000 (rcmsim run --max-steps N raises it)"), std::string::npos) << small.err;
  const CommandResult enough =
      runShipped("default.yaml", "--quiet --no-plots --max-time 1 --max-steps 1001", tmp / "e", tmp);
  EXPECT_EQ(enough.status, 4) << enough.err;  // ran, stopped by --max-time before the path's end
}

TEST(CliHardening, ACsvOverItsBudgetIsRefusedBeforeTheRun) {
  ScratchDir tmp("hard_csv");
  // a kinematic run at a 1e-5 s period for 60 s: 6e6 rows of 41 fields, 17 bytes each
  const CommandResult r = rcmsim("run '" + kScenarios + "default.yaml' --param mode=kinematic "
                                 "--param control.period=1e-5 --param control.lambda=1000 "
                                 "--param duration=60 --out '" + (tmp / "o") + "'", tmp);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("output.log_every: a timeseries.csv of about 4.18 GB (6e+06 rows of 41 "
                       "columns"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("over the budget of 2 GB"), std::string::npos) << r.err;
  EXPECT_EQ(lineCount(r.err), 1);
  EXPECT_FALSE(std::filesystem::exists(tmp / "o"));
  // the budget is the user's: a small one refuses the default run, whose CSV is about 15 MB
  const CommandResult small = rcmsim("run '" + kScenarios + "default.yaml' --max-csv-bytes 1000000 "
                                     "--out '" + (tmp / "s") + "'", tmp);
  EXPECT_EQ(small.status, 2) << small.err;
  EXPECT_NE(small.err.find("over the budget of 0.001 GB"), std::string::npos) << small.err;
  EXPECT_EQ(rcmsim("run '" + kScenarios + "default.yaml' --max-csv-bytes 0 --out '" + (tmp / "z") + "'",
                   tmp).status, 1);
  // the estimate's 17 bytes a field is above what the shipped runs write (docs: 12.9 to 15.6):
  // the whole default run, measured
  ASSERT_EQ(rcmsim("run '" + kScenarios + "default.yaml' --quiet --no-plots --out '" + (tmp / "d") + "'", tmp).status, 0);
  const std::string csv = readFile(tmp / "d/timeseries.csv");
  const double rows = static_cast<double>(lineCount(csv) - 1);
  const double columns = static_cast<double>(std::count(csv.begin(), csv.begin() + csv.find('\n'), ',') + 1);
  const double per_field = static_cast<double>(csv.size()) / (rows * columns);
  std::printf("default.yaml: %.0f rows of %.0f columns, %.2f bytes a field\n", rows, columns, per_field);
  EXPECT_EQ(columns, 41.0);
  EXPECT_GT(per_field, 14.0);
  EXPECT_LT(per_field, 17.0);
  // the other commands that write a run's CSV have the same budget: a case of `test`, and each
  // method of `compare`, before it runs
  const CommandResult t = rcmsim("test '" + kScenarios + "default.yaml' --max-csv-bytes 1000000 --out '" +
                                     (tmp / "t") + "'", tmp);
  EXPECT_EQ(t.status, 2) << t.out << t.err;
  EXPECT_NE(t.out.find("over the budget of 0.001 GB"), std::string::npos) << t.out;
  EXPECT_FALSE(std::filesystem::exists(tmp / "t/default/timeseries.csv"));
  const CommandResult c = rcmsim("compare '" + kScenarios + "default.yaml' --max-csv-bytes 1000000 --out '" +
                                     (tmp / "c") + "'", tmp);
  EXPECT_EQ(c.status, 2) << c.out << c.err;
  EXPECT_NE(c.err.find("over the budget of 0.001 GB"), std::string::npos) << c.err;
  EXPECT_EQ(lineCount(c.err), 1) << c.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "c"));
  // and within the budget they run: a short compare writes its CSVs
  const CommandResult ok = rcmsim("compare '" + kScenarios + "default.yaml' --methods task_priority --max-time 0.05 "
                                      "--no-plots --max-csv-bytes 1000000 --out '" + (tmp / "k") + "'", tmp);
  EXPECT_TRUE(ok.status == 0 || ok.status == 4) << ok.err;
  EXPECT_TRUE(std::filesystem::exists(tmp / "k/task_priority/timeseries.csv"));
}

TEST(CliHardening, AVideoOverItsBudgetIsRefusedBeforeTheRun) {
  ScratchDir tmp("hard_video");
  const CommandResult r = runShipped(
      "default.yaml", "--video --param output.width=4096 --param output.height=4096 --param output.fps=240",
      tmp / "o", tmp);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("output.fps: a video of 9601 frames of 4096x4096 (40 s at 240 fps) is 1.61e+11 pixels, over the budget of 2e+10"),
            std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "o"));
}

TEST(CliHardening, AnEncoderThatDiesEndsTheRunAtOnceWithExitThree) {
  ScratchDir tmp("hard_encoder");
  std::filesystem::create_directories(tmp / "bin");
  writeText(tmp / "bin/ffmpeg",
            "#!/bin/sh\nhead -c 2000000 > /dev/null\necho 'fake ffmpeg: Invalid data found' >&2\nexit 1\n");
  std::filesystem::permissions(tmp / "bin/ffmpeg", std::filesystem::perms::owner_all);
  const CommandResult r = runShell("PATH='" + (tmp / "bin") + "':\"$PATH\" '" + RCMSIM_BINARY + "' run '" +
                                       kScenarios + "default.yaml' --video --quiet --out '" + (tmp / "o") + "'",
                                   tmp);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("fake ffmpeg: Invalid data found"), std::string::npos) << r.err;  // its own words
  EXPECT_NE(r.err.find("output failed: "), std::string::npos) << r.err;
  const std::string m = readFile(tmp / "o/metrics.json");
  EXPECT_NE(m.find("\"completed\": false"), std::string::npos) << m;
  // at once: 2 MB of frames is a few frames, not the 23 s of the run
  EXPECT_LT(jsonNumber(m, "sim_time_s"), 2.0) << m;
  // and metrics.json says why (docs/hardening.md)
  EXPECT_NE(m.find("\"abort_reason\": \"output failed: "), std::string::npos) << m;
  EXPECT_NE(m.find("ffmpeg"), std::string::npos) << m;
}

// a long run (300 s of slow insertion), signalled once its CSV has rows (the writer thread
// flushes 512 rows at a time to timeseries.csv.tmp), then half a second later
CommandResult runAndSignal(const std::string& signal, const ScratchDir& tmp) {
  const std::string csv_tmp = tmp / "o/timeseries.csv.tmp";
  // (braces: the test's redirections then take the background run's output too)
  return runShell("{ '" + std::string(RCMSIM_BINARY) + "' run '" + kScenarios +
                      "default.yaml' --video --quiet --param duration=300 --param control.v_tissue=0.0002 "
                      "--param 'expect={}' --out '" + (tmp / "o") + "' & pid=$!; i=0; while [ ! -s '" + csv_tmp +
                      "' ] && [ $i -lt 300 ]; do sleep 0.1; i=$((i+1)); done; sleep 0.5; kill -" + signal +
                      " $pid; wait $pid; }",
                  tmp);
}

void expectInterruptedRun(const ScratchDir& tmp) {
  const std::string m = readFile(tmp / "o/metrics.json");
  // docs/hardening.md: the figures of the run up to the interrupt are drawn
  for (const char* f : {"errors.png", "path.png", "force.png"}) {
    EXPECT_TRUE(std::filesystem::exists(tmp / (std::string("o/") + f))) << f;
  }
  EXPECT_NE(m.find("\"completed\": false"), std::string::npos) << m;
  EXPECT_NE(m.find("\"abort_reason\": \"interrupted\""), std::string::npos) << m;
  const double t = jsonNumber(m, "sim_time_s");
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 300.0);
  // the CSV is closed (renamed into place) and ends at the interrupt
  const std::string csv = readFile(tmp / "o/timeseries.csv");
  ASSERT_GT(csv.size(), 100u);
  EXPECT_EQ(csv.back(), '\n');
  // the video is closed and playable: ffprobe reads a duration up to the interrupt
  const CommandResult probe = runShell("ffprobe -v error -show_entries format=duration -of csv=p=0 '" +
                                           (tmp / "o/video.mp4") + "'",
                                       tmp);
  ASSERT_EQ(probe.status, 0) << probe.err;
  EXPECT_NEAR(std::stod(probe.out), t, 0.2) << probe.out;
}

TEST(CliHardening, SigintEndsTheRunWithItsOutputsClosedAndExit130) {
  ScratchDir tmp("hard_sigint");
  const CommandResult r = runAndSignal("INT", tmp);
  EXPECT_EQ(r.status, 130) << r.err;
  EXPECT_NE(r.err.find("run interrupted by signal 2"), std::string::npos) << r.err;
  expectInterruptedRun(tmp);
}

TEST(CliHardening, SigtermEndsTheRunWithItsOutputsClosedAndExit143) {
  ScratchDir tmp("hard_sigterm");
  const CommandResult r = runAndSignal("TERM", tmp);
  EXPECT_EQ(r.status, 143) << r.err;
  expectInterruptedRun(tmp);
}

// docs/hardening.md: ffmpeg runs in a process group of its own, so that a Ctrl-C at the terminal
// (SIGINT to rcmsim's whole group) reaches rcmsim alone, which then closes the video itself.
// rcmsim runs under setsid here, as a group leader, and the signal goes to its group (dash's
// kill needs -s for a group).
TEST(CliHardening, ACtrlCToTheWholeGroupLeavesFfmpegToRcmsimAndThePlayableVideo) {
  ScratchDir tmp("hard_pgroup");
  if (runShell("command -v setsid && command -v pgrep && command -v ps", tmp).status != 0) {
    GTEST_SKIP() << "needs setsid, pgrep and ps (Debian: util-linux, procps; tools/install-deps.sh --tests)";
  }
  const std::string csv_tmp = tmp / "o/timeseries.csv.tmp";
  const CommandResult r = runShell(
      "{ setsid '" + std::string(RCMSIM_BINARY) + "' run '" + kScenarios +
          "default.yaml' --video --quiet --param duration=300 --param control.v_tissue=0.0002 "
          "--param 'expect={}' --out '" + (tmp / "o") + "' & pid=$!; i=0; while [ ! -s '" + csv_tmp +
          "' ] && [ $i -lt 300 ]; do sleep 0.1; i=$((i+1)); done; sleep 0.5; "
          "child=$(pgrep -P $pid ffmpeg); echo \"pgids $(ps -o pgid= -p $pid | tr -d ' ') "
          "$(ps -o pgid= -p $child | tr -d ' ')\" >&2; kill -s INT -- -$pid; wait $pid; }",
      tmp);
  EXPECT_EQ(r.status, 130) << r.err;
  const std::size_t at = r.err.find("pgids ");
  ASSERT_NE(at, std::string::npos) << r.err;
  std::istringstream ids(r.err.substr(at + 6));
  std::string rcmsim_group, ffmpeg_group;
  ids >> rcmsim_group >> ffmpeg_group;
  EXPECT_FALSE(rcmsim_group.empty());
  EXPECT_FALSE(ffmpeg_group.empty()) << "no ffmpeg child found: " << r.err;
  EXPECT_NE(rcmsim_group, ffmpeg_group);
  expectInterruptedRun(tmp);
}

// docs/hardening.md: compare honours SIGINT too: every method's run ends at its next step with
// its folder closed (metrics.json marked interrupted, the CSV renamed into place), compare.csv
// is written, and the exit is 130
TEST(CliHardening, AnInterruptedCompareClosesEveryMethodsOutputs) {
  ScratchDir tmp("hard_compare_int");
  const std::string out = tmp / "c";
  const std::string csv_tmp = out + "/task_priority/timeseries.csv.tmp";
  const CommandResult r = runShell(
      "{ '" + std::string(RCMSIM_BINARY) + "' compare '" + kScenarios +
          "default.yaml' --methods task_priority,weighted --no-plots --no-expect --param duration=300 "
          "--param control.v_tissue=0.0002 --out '" + out + "' & pid=$!; i=0; while [ ! -s '" + csv_tmp +
          "' ] && [ $i -lt 300 ]; do sleep 0.1; i=$((i+1)); done; sleep 0.3; kill -INT $pid; wait $pid; }",
      tmp);
  EXPECT_EQ(r.status, 130) << r.err;
  EXPECT_NE(r.err.find("compare interrupted by signal 2"), std::string::npos) << r.err;
  for (const char* method : {"task_priority", "weighted"}) {
    SCOPED_TRACE(method);
    const std::string m = readFile(out + "/" + method + "/metrics.json");
    EXPECT_NE(m.find("\"abort_reason\": \"interrupted\""), std::string::npos) << m;
    EXPECT_LT(jsonNumber(m, "sim_time_s"), 300.0);
    EXPECT_TRUE(std::filesystem::exists(out + "/" + method + "/timeseries.csv"));
    EXPECT_FALSE(std::filesystem::exists(out + "/" + method + "/timeseries.csv.tmp"));
  }
  EXPECT_TRUE(std::filesystem::exists(out + "/compare.csv"));
}

// docs/hardening.md: a signal at once, during the start-up, ends `run` with its exit status and
// nothing written; and a command that keeps the default (render) ends at once without its output.
// SIGTERM: a background job of a non-interactive shell starts with SIGINT ignored.
TEST(CliHardening, ASignalDuringTheStartUpOrToRenderLeavesNothingWritten) {
  ScratchDir tmp("hard_startup");
  // the signal goes once the child is rcmsim (not the shell before its exec), during the start-up
  // (about 70 ms here); should it land after the start-up, the run's own close applies: either
  // way nothing half-written or unmarked
  const CommandResult run = runShell("{ '" + std::string(RCMSIM_BINARY) + "' run '" + kScenarios +
                                         "default.yaml' --quiet --out '" + (tmp / "o") +
                                         "' & pid=$!; i=0; while [ \"$(readlink /proc/$pid/exe)\" != '" +
                                         std::string(RCMSIM_BINARY) + "' ] && [ $i -lt 2000 ]; do i=$((i+1)); done; "
                                         "sleep 0.01; kill -TERM $pid; wait $pid; }",
                                     tmp);
  // (before main installs the handler the default action ends it, also with 143 and nothing
  // written; which of the three it was is printed)
  EXPECT_EQ(run.status, 143) << run.err;
  if (std::filesystem::exists(tmp / "o/metrics.json")) {
    std::printf("the signal came after the start-up\n");
    EXPECT_NE(readFile(tmp / "o/metrics.json").find("\"abort_reason\": \"interrupted\""), std::string::npos) << run.err;
  } else {
    std::printf("the signal came %s\n", run.err.find("before the run started: nothing written") != std::string::npos
                                            ? "during the start-up, to rcmsim's handler"
                                            : "before main (the default action)");
    EXPECT_FALSE(std::filesystem::exists(tmp / "o/timeseries.csv"));
    EXPECT_FALSE(std::filesystem::exists(tmp / "o/timeseries.csv.tmp"));
  }
  const CommandResult render = runShell("{ '" + std::string(RCMSIM_BINARY) + "' render '" + kScenarios +
                                            "default.yaml' --param duration=300 --param control.v_tissue=0.0002 "
                                            "--at 250 --out '" + (tmp / "f.png") +
                                            "' & pid=$!; sleep 0.5; kill -TERM $pid; wait $pid; }",
                                        tmp);
  EXPECT_EQ(render.status, 143) << render.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "f.png"));
}

TEST(CliHardening, AnInterruptedSweepResumesToTheSameBytes) {
  ScratchDir tmp("hard_resume");
  const std::string args = "sweep '" + kScenarios +
                           "default.yaml' --param control.v_tissue=0.001:0.003:6 --param control.lambda=10,20 "
                           "--jobs 2 --quiet --no-plots";
  rcmsim(args + " --out '" + (tmp / "full") + "'", tmp);
  // the cut comes once the partial file holds a finished point (not after a fixed sleep, which
  // raced the sweep on a loaded machine)
  const std::string partial = tmp / "cut/sweep.partial.csv";
  const CommandResult cut = runShell("{ '" + std::string(RCMSIM_BINARY) + "' " + args + " --out '" + (tmp / "cut") +
                                         "' & pid=$!; for i in $(seq 1 600); do "
                                         "[ -f '" + partial + "' ] && grep -q '^[0-9]' '" + partial + "' && break; "
                                         "sleep 0.05; done; kill -INT $pid; wait $pid; }",
                                     tmp);
  EXPECT_EQ(cut.status, 130) << cut.err;
  EXPECT_NE(cut.err.find("--resume"), std::string::npos) << cut.err;
  EXPECT_TRUE(std::filesystem::exists(tmp / "cut/sweep.partial.csv"));
  EXPECT_FALSE(std::filesystem::exists(tmp / "cut/sweep.csv"));
  const CommandResult resumed = rcmsim(args + " --resume '" + (tmp / "cut") + "'", tmp);
  EXPECT_EQ(resumed.status, 4) << resumed.err;  // as the full sweep: its slow points miss the path end
  EXPECT_EQ(readFile(tmp / "cut/sweep.csv"), readFile(tmp / "full/sweep.csv"));
  EXPECT_FALSE(std::filesystem::exists(tmp / "cut/sweep.partial.csv"));
  // nothing to resume in a finished folder, or with another grid
  const CommandResult again = rcmsim(args + " --resume '" + (tmp / "cut") + "'", tmp);
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("nothing to resume"), std::string::npos) << again.err;
}

TEST(CliHardening, SweepMergeTakesShardFolders) {
  ScratchDir tmp("hard_merge");
  const std::string args = "sweep '" + kScenarios +
                           "default.yaml' --param control.lambda=10,20,30 --set duration=11 --quiet --no-plots";
  rcmsim(args + " --out '" + (tmp / "whole") + "'", tmp);
  rcmsim(args + " --shard 1/2 --out '" + (tmp / "s1") + "'", tmp);
  rcmsim(args + " --shard 2/2 --out '" + (tmp / "s2") + "'", tmp);
  const CommandResult m =
      rcmsim("sweep-merge --out '" + (tmp / "m.csv") + "' '" + (tmp / "s1") + "' '" + (tmp / "s2/sweep.csv") + "'", tmp);
  EXPECT_EQ(m.status, 0) << m.err;
  EXPECT_EQ(readFile(tmp / "m.csv"), readFile(tmp / "whole/sweep.csv"));
  const CommandResult empty = rcmsim("sweep-merge --out '" + (tmp / "x.csv") + "' '" + tmp.path().string() + "'", tmp);
  EXPECT_EQ(empty.status, 2);
  EXPECT_NE(empty.err.find("a folder without sweep.csv"), std::string::npos) << empty.err;
}

// docs/outputs.md's one output rule, for every command that writes a FILE: a device, a pipe or
// a folder is refused before any work (exit 1, naming the option) and left as it is; a
// symbolic link is followed, its target written and the link kept
TEST(CliHardening, EveryOutputFileFollowsTheOneOutputRule) {
  namespace fs = std::filesystem;
  ScratchDir tmp("hard_outputs");
  const std::string scenario = "'" + kScenarios + "paper_replication.yaml'";
  // a 2 x 1 sweep to merge and plot
  ASSERT_EQ(rcmsim("sweep " + scenario + " --quiet --no-plots --param control.beta=-10,-5 "
                   "--param control.v_tissue=0.003 --out '" + (tmp / "sw") + "'", tmp).status, 0);
  struct Writer {
    std::string name, command;  // the command, with OUT for the output path
  };
  const std::vector<Writer> writers = {
      {"export-mjcf", "export-mjcf '" + kScenarios + "default.yaml' --out OUT"},
      {"test --junit", "test " + scenario + " --out '" + (tmp / "t") + "' --junit OUT"},
      {"sweep-merge", "sweep-merge --out OUT '" + (tmp / "sw/sweep.csv") + "'"},
      {"sweep-plot", "sweep-plot '" + (tmp / "sw/sweep.csv") + "' --metric rcm_error_max_m --out OUT"},
      {"render", "render '" + kScenarios + "default.yaml' --at 0 --out OUT"},
  };
  const auto with = [](std::string command, const std::string& out) {
    command.replace(command.find("OUT"), 3, "'" + out + "'");
    return command;
  };
  for (const Writer& w : writers) {
    SCOPED_TRACE(w.name);
    const std::string ext = w.name == "sweep-plot" || w.name == "render" ? ".png" : ".out";
    // a named pipe and a folder: refused, left as they are
    const std::string fifo = tmp / ("fifo" + ext);
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    const std::string folder = tmp / ("folder" + ext);
    fs::create_directories(folder);
    for (const std::string& out : {fifo, folder}) {
      const CommandResult r = rcmsim(with(w.command, out), tmp);
      EXPECT_EQ(r.status, 1) << r.err;
      EXPECT_NE(r.err.find(w.name == "test --junit" ? "--junit: " : "--out: "), std::string::npos)
          << r.err;
      EXPECT_NE(r.err.find("rcmsim writes regular files only"), std::string::npos) << r.err;
      EXPECT_EQ(lineCount(r.err), 1) << r.err;
    }
    EXPECT_TRUE(fs::is_fifo(fifo));
    EXPECT_TRUE(fs::is_directory(folder));
    fs::remove(fifo);
    // a character device of our own (root only: mknod), never /dev/null itself
    if (geteuid() == 0) {
      const std::string dev = tmp / ("null" + ext);
      ASSERT_EQ(mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);
      const CommandResult r = rcmsim(with(w.command, dev), tmp);
      EXPECT_EQ(r.status, 1) << r.err;
      EXPECT_NE(r.err.find("is a character device"), std::string::npos) << r.err;
      EXPECT_TRUE(fs::is_character_file(dev));
      fs::remove(dev);
    }
    // a symbolic link: its target is written, the link stays
    const std::string target = tmp / ("target" + ext);
    const std::string link = tmp / ("link" + ext);
    fs::create_symlink(target, link);
    const CommandResult r = rcmsim(with(w.command, link), tmp);
    EXPECT_TRUE(r.status == 0 || r.status == 4) << r.err;
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_TRUE(fs::is_regular_file(target));
    EXPECT_GT(fs::file_size(target), 0u);
    EXPECT_FALSE(fs::exists(target + ".tmp"));
    fs::remove(link);
  }
  // a --junit in a folder that does not exist fails before the suite runs
  const CommandResult missing =
      rcmsim("test " + scenario + " --out '" + (tmp / "t2") + "' --junit '" +
                 (tmp / "no/such/junit.xml") + "'", tmp);
  EXPECT_EQ(missing.status, 2) << missing.err;  // bad input, as a run's unusable --out DIR
  EXPECT_NE(missing.err.find("does not exist"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(tmp / "t2"));
}

// `test` and `baseline` honour SIGINT and SIGTERM like `run`: the running case ends
// "interrupted" with its outputs closed, the others are not run, the JUnit is written with both
// marked, no *.tmp is left, and a baseline never keeps an interrupted case
TEST(CliHardening, TestAndBaselineEndCleanlyOnASignal) {
  namespace fs = std::filesystem;
  ScratchDir tmp("hard_suite_signal");
  fs::create_directories(tmp / "suite");
  // a slow case (500 s of insertion), then a quick one that the signal keeps from running
  writeText(tmp / "suite/a_slow.yaml",
            "name: a_slow\nduration: 600\ncontrol:\n  v_tissue: 0.00002\npath:\n  points: "
            "[[0, 0, 0], [0, 0, -0.01]]\n");
  writeText(tmp / "suite/b_quick.yaml",
            "name: b_quick\nmode: kinematic\nduration: 1\npath:\n  points: [[0, 0, 0], [0, 0, "
            "-0.001]]\n");
  const auto signalled = [&](const std::string& command, const std::string& wait_for,
                             const char* signal) {
    return runShell("{ '" + std::string(RCMSIM_BINARY) + "' " + command + " & pid=$!; i=0; "
                    "while [ ! -s '" + wait_for + "' ] && [ $i -lt 300 ]; do sleep 0.1; "
                    "i=$((i+1)); done; sleep 0.3; kill -" + signal + " $pid; wait $pid; }",
                    tmp);
  };
  const CommandResult t = signalled("test '" + (tmp / "suite") + "' --jobs 1 --out '" +
                                        (tmp / "t") + "' --junit '" + (tmp / "junit.xml") + "'",
                                    tmp / "t/a_slow/timeseries.csv.tmp", "TERM");
  EXPECT_EQ(t.status, 143) << t.err;
  EXPECT_NE(t.err.find("test interrupted by signal 15"), std::string::npos) << t.err;
  const std::string junit = readFile(tmp / "junit.xml");
  EXPECT_NE(junit.find("interrupted"), std::string::npos) << junit;
  EXPECT_NE(junit.find("not run: interrupted by signal 15"), std::string::npos) << junit;
  const std::string m = readFile(tmp / "t/a_slow/metrics.json");
  EXPECT_NE(m.find("\"abort_reason\": \"interrupted\""), std::string::npos) << m;
  EXPECT_TRUE(fs::exists(tmp / "t/a_slow/timeseries.csv"));
  EXPECT_FALSE(fs::exists(tmp / "t/a_slow/timeseries.csv.tmp"));
  EXPECT_FALSE(fs::exists(tmp / "t/b_quick/metrics.json"));

  // baseline: the slow case's run is cut, and nothing of it is kept as a baseline
  const CommandResult b = signalled("baseline '" + (tmp / "suite") + "' --jobs 1 --out '" +
                                        (tmp / "b") + "'",
                                    tmp / "b/a_slow", "INT");
  EXPECT_EQ(b.status, 130) << b.err;
  EXPECT_NE(b.err.find("baseline interrupted by signal 2"), std::string::npos) << b.err;
  EXPECT_FALSE(fs::exists(tmp / "b/a_slow/metrics.json"));
  EXPECT_FALSE(fs::exists(tmp / "b/b_quick/metrics.json"));
}

// what a new user's hour found, each small: the suite takes *.yml, compare does not leave an
// earlier run's method folders, a robot.package_path that is not there is refused, and info
// says "warning:" once
TEST(CliHardening, SmallThingsANewUserFound) {
  namespace fs = std::filesystem;
  ScratchDir tmp("hard_small");
  fs::create_directories(tmp / "suite");
  writeText(tmp / "suite/short.yml",
            "name: short\nmode: kinematic\nduration: 0.2\npath:\n  points: [[0, 0, 0], [0, 0, -0.001]]\n");
  const CommandResult t = rcmsim("test '" + (tmp / "suite") + "' --out '" + (tmp / "t") + "'", tmp);
  EXPECT_NE(t.out.find("1 cases"), std::string::npos) << t.out << t.err;
  EXPECT_TRUE(fs::exists(tmp / "t/short/metrics.json"));

  const std::string scenario = "'" + kScenarios + "paper_replication.yaml'";
  ASSERT_NE(rcmsim("compare " + scenario + " --quiet --no-plots --out '" + (tmp / "c") + "'", tmp).status, 1);
  ASSERT_TRUE(fs::exists(tmp / "c/weighted/metrics.json"));
  writeText(tmp / "c/weighted/notes.txt", "mine");
  ASSERT_NE(rcmsim("compare " + scenario + " --quiet --no-plots --methods task_priority --out '" +
                   (tmp / "c") + "'", tmp).status, 1);
  EXPECT_FALSE(fs::exists(tmp / "c/augmented_jacobian"));
  EXPECT_FALSE(fs::exists(tmp / "c/weighted/metrics.json"));
  EXPECT_TRUE(fs::exists(tmp / "c/weighted/notes.txt"));  // the user's file stays
  EXPECT_TRUE(fs::exists(tmp / "c/task_priority/metrics.json"));

  const CommandResult p = rcmsim("validate " + scenario + " --param 'robot.package_path=[no_such_dir]'", tmp);
  EXPECT_EQ(p.status, 2) << p.err;
  EXPECT_NE(p.err.find("robot.package_path[0]: 'no_such_dir' ("), std::string::npos) << p.err;
  EXPECT_NE(p.err.find(") is not a folder"), std::string::npos) << p.err;

  // a URDF with a warning (a mesh that is not there): info says "warning:" once, after the file
  std::string urdf = readFile(std::string(RCMSIM_MODEL_DIR) + "/arm.urdf");
  const auto link = urdf.find('>', urdf.find("<link name=")) + 1;
  urdf.insert(link, "<visual><geometry><mesh filename=\"missing_mesh.stl\"/></geometry></visual>");
  writeText(tmp / "arm.urdf", urdf);
  writeText(tmp / "arm.yaml", "name: arm\nrobot:\n  urdf: arm.urdf\npath:\n  points: [[0, 0, 0], [0, 0, -0.01]]\n");
  const CommandResult i = rcmsim("info '" + (tmp / "arm.yaml") + "'", tmp);
  const std::string said = i.out + i.err;
  EXPECT_NE(said.find("\n" + (tmp / "arm.urdf") + ": warning: mesh 'missing_mesh.stl'"), std::string::npos) << said;
  EXPECT_EQ(said.find("warning: " + (tmp / "arm.urdf") + ": warning:"), std::string::npos) << said;
}

}  // namespace
}  // namespace rcmsim::testing
