// Whole runs through the command line: outputs, determinism, exit statuses, video invariance.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_test_util.hpp"

namespace rcmsim::testing {
namespace {

const std::string kScenarios = RCMSIM_SCENARIO_DIR "/";

// metrics.json without its wall-clock fields (the only values allowed to differ between runs)
std::string withoutWallClock(const std::string& json) {
  std::string out;
  std::size_t pos = 0;
  while (pos < json.size()) {
    const auto eol = json.find('\n', pos);
    const std::string line = json.substr(pos, eol == std::string::npos ? std::string::npos : eol - pos + 1);
    if (line.find("wall_time_s\"") == std::string::npos && line.find("\"realtime_factor\"") == std::string::npos) {
      out += line;
    }
    if (eol == std::string::npos) break;
    pos = eol + 1;
  }
  return out;
}

TEST(CliRun, KinematicRunWritesEveryOutput) {
  ScratchDir tmp("run_outputs");
  const std::string out = tmp / "out";
  const CommandResult r = rcmsim("run '" + kScenarios + "paper_replication.yaml' --quiet --out '" + out + "'", tmp);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  for (const char* f : {"metrics.json", "timeseries.csv", "errors.png", "path.png"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  }
  EXPECT_FALSE(std::filesystem::exists(out + "/timeseries.csv.tmp"));
  const std::string m = readFile(out + "/metrics.json");
  EXPECT_NE(m.find("\"completed\": true"), std::string::npos) << m;
  EXPECT_NE(m.find("\"trocar_force_n\": null"), std::string::npos) << "kinematic mode has no trocar";
  EXPECT_EQ(jsonNumber(m, "insertion.path_progress"), 1.0);
  // the summary names the scenario
  EXPECT_NE(r.out.find("paper_replication"), std::string::npos);
}

TEST(CliRun, SameScenarioTwiceIsBitIdentical) {
  ScratchDir tmp("run_determinism");
  for (const std::string sc : {"paper_replication.yaml", "default.yaml"}) {
    const std::string a = tmp / ("a_" + sc), b = tmp / ("b_" + sc);
    const std::string args = "run '" + kScenarios + sc + "' --quiet --no-plots --max-time 9 --out ";
    ASSERT_LE(rcmsim(args + "'" + a + "'", tmp).status, 4);
    ASSERT_LE(rcmsim(args + "'" + b + "'", tmp).status, 4);
    const std::string ca = readFile(a + "/timeseries.csv"), cb = readFile(b + "/timeseries.csv");
    ASSERT_GT(ca.size(), 1000u) << sc;
    EXPECT_TRUE(ca == cb) << sc << ": timeseries.csv differs between two identical runs";
    EXPECT_EQ(withoutWallClock(readFile(a + "/metrics.json")), withoutWallClock(readFile(b + "/metrics.json")));
  }
}

TEST(CliRun, VideoDoesNotChangeTheSimulation) {
  ScratchDir tmp("run_video");
  const std::string a = tmp / "plain", b = tmp / "video";
  // side by side: the overview (left half) and the incision close-up (right half)
  const std::string args = "run '" + kScenarios + "default.yaml' --quiet --no-plots --max-time 8 --param output.width=640 --param output.height=240 --param output.side_by_side=true --out ";
  const CommandResult ra = rcmsim(args + "'" + a + "'", tmp);
  const CommandResult rb = rcmsim(args + "'" + b + "' --video", tmp);
  ASSERT_EQ(ra.status, rb.status) << ra.err << rb.err;
  EXPECT_TRUE(readFile(a + "/timeseries.csv") == readFile(b + "/timeseries.csv"));
  EXPECT_EQ(withoutWallClock(readFile(a + "/metrics.json")), withoutWallClock(readFile(b + "/metrics.json")));

  // the video is H.264 / yuv420p at the requested size with duration x fps +- 1 frames
  const CommandResult probe = runShell(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,pix_fmt,width,height,nb_read_frames -of default=nw=1 '" + b + "/video.mp4'",
      tmp);
  ASSERT_EQ(probe.status, 0) << probe.err;
  EXPECT_NE(probe.out.find("codec_name=h264"), std::string::npos) << probe.out;
  EXPECT_NE(probe.out.find("pix_fmt=yuv420p"), std::string::npos);
  EXPECT_NE(probe.out.find("width=640"), std::string::npos);
  EXPECT_NE(probe.out.find("height=240"), std::string::npos);
  const auto p = probe.out.find("nb_read_frames=");
  ASSERT_NE(p, std::string::npos);
  const long frames = std::strtol(probe.out.c_str() + p + 15, nullptr, 10);
  const double sim_time = jsonNumber(readFile(b + "/metrics.json"), "sim_time_s");
  EXPECT_NEAR(static_cast<double>(frames), sim_time * 30.0, 1.0 + 1e-9) << "frames " << frames;

  // a decoded frame near the end (insertion) is not blank and shows what it should: the arm's
  // light grey, the magenta tool-tip trace, and the green reference path (pale under the
  // translucent tissue plate, seen in the close-up)
  const std::string raw = tmp / "frame.rgb";
  ASSERT_EQ(runShell("ffmpeg -v error -y -ss 7.9 -i '" + b + "/video.mp4' -frames:v 1 -f rawvideo -pix_fmt rgb24 '" + raw + "'", tmp).status, 0);
  const std::string px = readFile(raw);
  ASSERT_EQ(px.size(), 640u * 240u * 3u);
  double sum = 0, sum2 = 0;
  long grey = 0, magenta = 0, green = 0;
  for (std::size_t p = 0; p + 2 < px.size(); p += 3) {
    const int r = static_cast<unsigned char>(px[p]), g = static_cast<unsigned char>(px[p + 1]),
              bl = static_cast<unsigned char>(px[p + 2]);
    const int lo = std::min({r, g, bl}), hi = std::max({r, g, bl});
    if (lo >= 165 && hi - lo <= 18) ++grey;
    if (r >= 150 && bl >= 120 && g <= r - 80) ++magenta;
    if (g >= r + 25 && g >= bl + 40) ++green;
    const double y = (r + g + bl) / 3.0;
    sum += y;
    sum2 += y * y;
  }
  const double n = 640.0 * 240.0, variance = sum2 / n - (sum / n) * (sum / n);
  EXPECT_GT(variance, 200.0);
  // the arm: 2513 grey pixels measured with the log-axis live plot, whose translucent panel
  // covers part of it (the frame is a video frame, so its exact count varies with the encoder)
  EXPECT_GT(grey, 640 * 240 / 75) << "arm grey pixels";
  EXPECT_GT(magenta, 50) << "tool-tip trace pixels";
  EXPECT_GT(green, 10) << "reference path pixels";
}

TEST(CliRun, PlotsWithoutVideoLoadNoOSMesa) {
  ScratchDir tmp("run_no_osmesa");
  // the dynamic loader names every library it loads; the figures come from gnuplot, not OpenGL
  const std::string cmd = std::string("LD_DEBUG=libs '") + RCMSIM_BINARY + "' run '" + kScenarios +
                          "default.yaml' --quiet --out '" + (tmp / "run") + "'";
  CommandResult r = runShell(cmd + " --max-time 11", tmp);
  EXPECT_TRUE(r.status == 0 || r.status == 4) << r.err.substr(0, 500);
  EXPECT_TRUE(std::filesystem::is_regular_file(tmp / "run/errors.png"));
  EXPECT_EQ(r.err.find("OSMesa"), std::string::npos);
  // negative control: with a video the same probe sees OSMesa being loaded
  r = runShell(cmd + " --video --max-time 0.5", tmp);
  EXPECT_NE(r.err.find("OSMesa"), std::string::npos);
}

TEST(CliRun, ExpectFailureExitsFour) {
  ScratchDir tmp("run_expect");
  const CommandResult r = rcmsim("run '" + kScenarios + "paper_replication.yaml' --quiet --no-plots --param expect.rcm_error_max=1e-15 --out '" + (tmp / "o") + "'", tmp);
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.err.find("rcm_error_max"), std::string::npos) << r.err;
  EXPECT_NE(readFile(tmp / "o/metrics.json").find("\"passed\": false"), std::string::npos);
}

TEST(CliRun, WatchdogAbortExitsThreeWithIncompleteMetricsAndPlayableVideo) {
  ScratchDir tmp("run_abort");
  const std::string out = tmp / "o";
  // a 1 um RCM limit trips as soon as the insertion starts
  const CommandResult r = rcmsim("run '" + kScenarios + "default.yaml' --quiet --video --param output.width=160 --param output.height=120 --param watchdog.rcm_error_limit=1e-9 --out '" + out + "'", tmp);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("watchdog"), std::string::npos) << r.err;
  const std::string m = readFile(out + "/metrics.json");
  EXPECT_NE(m.find("\"completed\": false"), std::string::npos) << m;
  EXPECT_NE(m.find("watchdog"), std::string::npos);
  const CommandResult probe = runShell("ffprobe -v error -show_entries stream=codec_name -of csv=p=0 '" + out + "/video.mp4'", tmp);
  EXPECT_EQ(probe.status, 0) << probe.err;
  EXPECT_NE(probe.out.find("h264"), std::string::npos);
}

TEST(CliRun, ARunStoppedInTheApproachReportsNullsNotZeros) {
  ScratchDir tmp("run_nulls");
  const std::string out = tmp / "out";
  const CommandResult r = runShipped("default.yaml", "--no-plots --max-time 2", out, tmp);
  EXPECT_EQ(r.status, 4) << r.out << r.err;  // its expect thresholds need the insertion
  const std::string m = readFile(out + "/metrics.json");
  EXPECT_NE(m.find("\"duration_s\": null"), std::string::npos) << m;
  EXPECT_NE(m.find("\"rcm_error_m\": null"), std::string::npos) << m;
  EXPECT_NE(m.find("\"path_error_m\": null"), std::string::npos) << m;
  EXPECT_NE(m.find("\"rcm_drift\": null"), std::string::npos) << m;
  // the tip's distance at the end was measured: it is reported, and it is not zero
  EXPECT_GT(jsonNumber(m, "approach.final_tip_to_incision_m"), 0.01);
  EXPECT_NE(r.out.find("approach : not finished after 2.000 s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("insertion: not reached"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("RCM error : max 0 m"), std::string::npos) << r.out;
  // --quiet: one line, which says the same
  const CommandResult q = runShipped("default.yaml", "--no-plots --quiet --max-time 2", tmp / "q", tmp);
  EXPECT_EQ(q.status, 4);
  EXPECT_EQ(lineCount(q.out), 1) << q.out;
  EXPECT_NE(q.out.find("default: duration, insertion not reached -> "), std::string::npos) << q.out;
}

TEST(CliRun, QuietPrintsOneLineWithTheHeadlineFigures) {
  ScratchDir tmp("run_quiet");
  const CommandResult q = runShipped("paper_replication.yaml", "--no-plots --quiet", tmp / "q", tmp);
  EXPECT_EQ(q.status, 0) << q.err;
  EXPECT_EQ(lineCount(q.out), 1) << q.out;
  EXPECT_EQ(q.out.rfind("paper_replication: path_end, RCM max ", 0), 0u) << q.out;
  EXPECT_NE(q.out.find(" m, path RMS "), std::string::npos) << q.out;
  EXPECT_NE(q.out.find("-> " + (tmp / "q") + "/\n"), std::string::npos) << q.out;
  const CommandResult full = runShipped("paper_replication.yaml", "--no-plots", tmp / "f", tmp);
  EXPECT_GT(lineCount(full.out), 4) << full.out;
}

TEST(CliRun, AReusedFolderKeepsNoOutputOfTheEarlierRun) {
  ScratchDir tmp("run_reuse");
  const std::string out = tmp / "out";
  const std::string run = "run '" + kScenarios + "paper_replication.yaml' --quiet --out '" + out + "'";
  ASSERT_EQ(rcmsim(run, tmp).status, 0);
  ASSERT_TRUE(std::filesystem::exists(out + "/errors.png"));
  { std::ofstream(out + "/notes.txt") << "mine"; }
  ASSERT_EQ(rcmsim(run + " --no-plots", tmp).status, 0);
  EXPECT_FALSE(std::filesystem::exists(out + "/errors.png")) << "an old plot beside new metrics";
  EXPECT_FALSE(std::filesystem::exists(out + "/path.png"));
  EXPECT_TRUE(std::filesystem::exists(out + "/metrics.json"));
  EXPECT_TRUE(std::filesystem::exists(out + "/notes.txt")) << "files rcmsim does not own stay";
}

TEST(CliRun, ANonPositiveMaxTimeIsABadCommandLine) {
  ScratchDir tmp("run_max_time");
  const CommandResult r = runShipped("default.yaml", "--max-time -1", tmp / "o", tmp);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("--max-time -1 must be > 0 s"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "o"));
}

TEST(CliRun, TheTrocarForceWatchdogAbortsWithExitThree) {
  ScratchDir tmp("run_force_watchdog");
  const std::string out = tmp / "out";
  // sharp_corners presses the ring with up to about 0.043 N: a 0.02 N limit trips during insertion
  const CommandResult r = runShipped(
      "sharp_corners.yaml", "--quiet --no-plots --param watchdog.trocar_force_limit=0.02", out, tmp);
  EXPECT_EQ(r.status, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("watchdog: trocar force"), std::string::npos) << r.err;
  const std::string m = readFile(out + "/metrics.json");
  EXPECT_NE(m.find("\"completed\": false"), std::string::npos);
  EXPECT_NE(m.find("exceeds watchdog.trocar_force_limit 0.02 N"), std::string::npos) << m;
  EXPECT_GT(jsonNumber(m, "insertion.trocar_force_n.max"), 0.02);
}

TEST(CliRun, AMuJoCoWarningAbortsWithExitThreeAndTheStepTime) {
  ScratchDir tmp("run_mujoco_warning");
  const std::string out = tmp / "out";
  // a 1e9 N/m trocar mount is far too stiff for the 1 ms explicit spring: once the tool touches
  // the ring the trocar's motion grows until MuJoCo flags a bad acceleration (the force
  // watchdog, which would trip a step before, is raised out of the way)
  const CommandResult r = runShipped(
      "default.yaml",
      "--quiet --no-plots --param trocar.stiffness=1e9 --param watchdog.trocar_force_limit=1e6", out,
      tmp);
  EXPECT_EQ(r.status, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("run aborted: MuJoCo warning: mjWARN_BADQACC"), std::string::npos) << r.err;
  const std::string m = readFile(out + "/metrics.json");
  EXPECT_NE(m.find("\"completed\": false"), std::string::npos);
  // the reason names the control step, not the time MuJoCo's reset left in the data
  const std::size_t at = m.find("in the step from t = ");
  ASSERT_NE(at, std::string::npos) << m;
  const double t_abort = std::stod(m.substr(at + 21));
  EXPECT_GT(t_abort, jsonNumber(m, "approach.duration_s")) << m;
  EXPECT_NEAR(t_abort + 0.001, jsonNumber(m, "sim_time_s"), 1e-6) << m;  // one 1 ms period on
}

TEST(CliRun, AnInverseKinematicsFailureAbortsWithExitThree) {
  ScratchDir tmp("run_ik_failure");
  const std::string out = tmp / "out";
  // the kinematic pose plant cannot follow the approach to an incision 0.8 m out
  const CommandResult r = runShipped(
      "paper_replication.yaml", "--quiet --no-plots --param 'trocar.position=[0.8, 0, 0.25]'", out, tmp);
  EXPECT_EQ(r.status, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("inverse kinematics did not converge"), std::string::npos) << r.err;
  const std::string m = readFile(out + "/metrics.json");
  EXPECT_NE(m.find("\"completed\": false"), std::string::npos);
}

TEST(CliRun, RenderNeedsATimeInsideTheRunAndAPngName) {
  ScratchDir tmp("render_args");
  const std::string sc = "render '" + kScenarios + "paper_replication.yaml' ";
  const CommandResult no_at = rcmsim(sc + "--out '" + (tmp / "a.png") + "'", tmp);
  EXPECT_EQ(no_at.status, 1) << no_at.err;
  EXPECT_NE(no_at.err.find("render needs --at"), std::string::npos) << no_at.err;
  const CommandResult jpg = rcmsim(sc + "--at 1 --out '" + (tmp / "a.jpg") + "'", tmp);
  EXPECT_EQ(jpg.status, 1) << jpg.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "a.jpg"));
  // the path ends at 46.7 s: a frame at 500 s does not exist, and none is drawn in its place
  const CommandResult late = rcmsim(sc + "--at 500 --out '" + (tmp / "late.png") + "'", tmp);
  EXPECT_EQ(late.status, 1) << late.err;
  EXPECT_NE(late.err.find("past the end of the run (it ended at t = 46.700 s: path_end)"),
            std::string::npos)
      << late.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "late.png"));
}

TEST(CliRun, ValidateChecksTheVideoSettingsARunWouldNeed) {
  ScratchDir tmp("validate_video");
  // without ffmpeg on PATH, a scenario asking for a video does not validate
  const CommandResult r = runShell("PATH=/nonexistent '" + std::string(RCMSIM_BINARY) + "' validate '" +
                                       kScenarios + "default.yaml' --param output.video=true "
                                       "--param output.plots=false",
                                   tmp);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("ffmpeg not found"), std::string::npos) << r.err;
  // and one with plots (the default) needs gnuplot
  const CommandResult g = runShell("PATH=/nonexistent '" + std::string(RCMSIM_BINARY) + "' validate '" +
                                       kScenarios + "default.yaml'",
                                   tmp);
  EXPECT_EQ(g.status, 2) << g.out << g.err;
  EXPECT_NE(g.err.find("gnuplot not found"), std::string::npos) << g.err;
  EXPECT_EQ(rcmsim("validate '" + kScenarios + "default.yaml' --param output.video=true", tmp).status, 0);
}

}  // namespace
}  // namespace rcmsim::testing
