// The patient moves (docs/disturbances.md): the disturbance and sensing keys, end to end.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_test_util.hpp"

namespace rcmsim::testing {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> f;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) f.push_back(cell);
  if (!line.empty() && line.back() == ',') f.emplace_back();
  return f;
}

std::size_t columnIndex(const std::string& header, const std::string& name) {
  const std::vector<std::string> h = splitCsv(header);
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (h[i] == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// metrics.json without the lines that hold wall-clock times
std::string withoutTimes(const std::string& json) {
  std::string out, line;
  std::istringstream in(json);
  while (std::getline(in, line)) {
    if (line.find("wall_time_s") != std::string::npos || line.find("realtime_factor") != std::string::npos) continue;
    out += line + "\n";
  }
  return out;
}

// A file with every disturbance on, each set to zero by --param, runs bit for bit as the file
// without them; and each one left on alone changes the run (so every --param below reaches
// what it names: a key that did nothing would pass the first half and fail the second).
TEST(CliDisturbance, EveryDisturbanceAtZeroGivesTheUndisturbedRunBitForBit) {
  ScratchDir tmp("dist_zero");
  const std::string opts = "--quiet --no-plots --max-time 13";
  std::string text = readFile(std::string(RCMSIM_SCENARIO_DIR) + "/default.yaml");
  const auto insertAfter = [&](const std::string& line, const std::string& what) {
    const std::size_t at = text.find("\n" + line + "\n");
    ASSERT_NE(at, std::string::npos) << line;
    text.insert(at + line.size() + 2, what);
  };
  insertAfter("control:", "  incision_estimate: measured\n");
  insertAfter("robot:", "  joint_friction: 0.5\n");
  ASSERT_EQ(text.find("\nsensing:"), std::string::npos);
  ASSERT_EQ(text.find("\ndisturbance:"), std::string::npos);
  text += "sensing:\n  joint_noise_std: 2.0e-6\n  command_delay: 2\n"
          "disturbance:\n  trocar_motion:\n    amplitude: [0, 0, 0.001]\n  registration_error: [0.0002, 0, 0]\n";
  const std::string disturbed = tmp / "disturbed.yaml";
  std::ofstream(disturbed) << text;
  const std::vector<std::pair<std::string, std::string>> zeros = {
      {"disturbance.trocar_motion.amplitude", "[0, 0, 0]"},
      {"disturbance.registration_error", "[0, 0, 0]"},
      {"control.incision_estimate", "nominal"},
      {"sensing.joint_noise_std", "0"},
      {"sensing.command_delay", "0"},
      {"robot.joint_friction", "0"},
  };
  const auto run = [&](const std::string& out, std::size_t keep) {
    std::string args = "run '" + disturbed + "' " + opts + " --out '" + (tmp / out) + "'";
    for (std::size_t i = 0; i < zeros.size(); ++i) {
      if (i != keep) args += " --param '" + zeros[i].first + "=" + zeros[i].second + "'";
    }
    return rcmsim(args, tmp);
  };
  ASSERT_EQ(runShipped("default.yaml", opts, tmp / "plain", tmp).status, 4);  // stopped early
  ASSERT_EQ(run("zero", zeros.size()).status, 4);
  const std::string plain = readFile(tmp / "plain/timeseries.csv");
  ASSERT_GT(plain.size(), 10000u);
  EXPECT_EQ(plain, readFile(tmp / "zero/timeseries.csv"));
  EXPECT_EQ(withoutTimes(readFile(tmp / "plain/metrics.json")), withoutTimes(readFile(tmp / "zero/metrics.json")));
  for (std::size_t k = 0; k < zeros.size(); ++k) {
    SCOPED_TRACE(zeros[k].first + " left on");
    const std::string out = "on_" + std::to_string(k);
    const CommandResult r = run(out, k);
    ASSERT_TRUE(r.status == 0 || r.status == 4) << r.err;
    EXPECT_NE(readFile(tmp / (out + "/timeseries.csv")), plain);
  }
}

TEST(CliDisturbance, SeededNoiseRerunsAreIdenticalAndAnotherSeedDiffers) {
  ScratchDir tmp("dist_seed");
  const std::string opts = "--quiet --no-plots --max-time 11.5 --param sensing.joint_noise_std=1e-5";
  runShipped("default.yaml", opts + " --param seed=3", tmp / "a", tmp);
  runShipped("default.yaml", opts + " --param seed=3", tmp / "b", tmp);
  runShipped("default.yaml", opts + " --param seed=4", tmp / "c", tmp);
  const std::string a = readFile(tmp / "a/timeseries.csv");
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a, readFile(tmp / "b/timeseries.csv"));
  EXPECT_NE(a, readFile(tmp / "c/timeseries.csv"));
}

TEST(CliDisturbance, ARegistrationErrorMovesTheControllersIncisionAndLoadsTheTrocar) {
  ScratchDir tmp("dist_registration");
  const std::string opts = "--quiet --no-plots --max-time 16";
  runShipped("default.yaml", opts, tmp / "plain", tmp);
  runShipped("default.yaml", opts + " --param 'disturbance.registration_error=[0.0006, 0, 0]'",
             tmp / "reg", tmp);
  const std::string plain = readFile(tmp / "plain/metrics.json");
  const std::string reg = readFile(tmp / "reg/metrics.json");
  // nominal estimate: the controller's point is off by the error, all the time
  EXPECT_NEAR(jsonNumber(reg, "insertion.incision_estimate_error_m.max"), 0.0006, 1e-15);
  EXPECT_NEAR(jsonNumber(reg, "insertion.incision_estimate_error_m.mean"), 0.0006, 1e-15);
  EXPECT_EQ(jsonNumber(plain, "insertion.incision_estimate_error_m.max"), 0.0);
  // the tool pivots 0.6 mm beside the incision: more than the 0.5 mm clearance, so it pushes
  EXPECT_GT(jsonNumber(reg, "insertion.rcm_error_m.max"), 0.0005);
  EXPECT_GT(jsonNumber(reg, "insertion.trocar_force_n.max"),
            2.0 * jsonNumber(plain, "insertion.trocar_force_n.max"));
}

TEST(CliDisturbance, BreathingWithTheNominalIncisionTearsWhereTheMeasuredOneFollows) {
  ScratchDir tmp("dist_breathing");
  const CommandResult nominal = runShipped(
      "breathing.yaml", "--quiet --no-plots --param control.incision_estimate=nominal", tmp / "n", tmp);
  EXPECT_EQ(nominal.status, 3) << nominal.err;
  EXPECT_NE(nominal.err.find("watchdog: RCM error"), std::string::npos) << nominal.err;
  const CommandResult measured = runShipped("breathing.yaml", "--quiet --no-plots", tmp / "m", tmp);
  EXPECT_EQ(measured.status, 0) << measured.err;
  const std::string n = readFile(tmp / "n/metrics.json"), m = readFile(tmp / "m/metrics.json");
  // the targets with the measured estimate: RCM (trocar centre) <= 0.1 mm, force <= 0.5 N
  EXPECT_LE(jsonNumber(m, "insertion.rcm_error_trocar_m.max"), 1e-4);
  EXPECT_LE(jsonNumber(m, "insertion.trocar_force_n.max"), 0.5);
  EXPECT_GT(jsonNumber(n, "insertion.trocar_force_n.max"), 0.5);
}

// measured: the trocar's reading less the wall's stretch (wrist force / stiffness) is where the
// patient holds the incision; the tool pivots there and leaves the trocar at its anchor. The
// tracker alone follows the trocar its tool pushes, and pushes it further (docs/disturbances.md)
TEST(CliDisturbance, TheMeasuredEstimateLeavesTheTrocarAtItsAnchorWhereTheTrackerPushesIt) {
  ScratchDir tmp("dist_anchor");
  const std::string opts = "--quiet --no-plots --param 'expect={}'";
  const CommandResult m = runShipped("breathing.yaml", opts, tmp / "m", tmp);
  const CommandResult t = runShipped(
      "breathing.yaml", opts + " --param control.incision_estimate=tracker", tmp / "t", tmp);
  const CommandResult k = runShipped(
      "breathing.yaml", opts + " --param sensing.wall_stiffness_scale=0.5", tmp / "k", tmp);
  const CommandResult s = runShipped(
      "breathing.yaml", opts + " --param sensing.wall_stiffness_scale=2", tmp / "s", tmp);
  ASSERT_EQ(m.status, 0) << m.err;
  ASSERT_EQ(t.status, 0) << t.err;
  ASSERT_EQ(k.status, 0) << k.err;
  ASSERT_EQ(s.status, 0) << s.err;
  const std::string jm = readFile(tmp / "m/metrics.json"), jt = readFile(tmp / "t/metrics.json"),
                    jk = readFile(tmp / "k/metrics.json"), js = readFile(tmp / "s/metrics.json");
  // the targets: trocar displacement <= 0.1 mm, RCM to the trocar centre <= 25 um
  EXPECT_LE(jsonNumber(jm, "insertion.trocar_displacement_m.max"), 1e-4);
  EXPECT_LE(jsonNumber(jm, "insertion.rcm_error_trocar_m.max"), 25e-6);
  EXPECT_LE(jsonNumber(jm, "insertion.rcm_error_m.max"), 50e-6);  // to the anchor's incision
  EXPECT_EQ(jsonNumber(jm, "command.limited_steps"), 0.0);
  EXPECT_GT(jsonNumber(jt, "insertion.trocar_displacement_m.max"), 1e-4);
  EXPECT_GT(jsonNumber(jt, "insertion.rcm_error_m.max"), 1e-4);
  // assumed half as stiff as it is, the estimate takes out twice the stretch: the tool keeps off
  // the ring, within the target. Assumed twice as stiff, it takes out half: the tool pushes
  // the trocar as the tracker alone does (docs/disturbances.md: identify the wall low)
  EXPECT_LE(jsonNumber(jk, "insertion.trocar_displacement_m.max"), 1e-4);
  EXPECT_GT(jsonNumber(js, "insertion.trocar_displacement_m.max"), 1e-4);
}

// the noise target on the case where it is closest (default.yaml, 6 mm at 0.25 Hz,
// normal vertical): with 20 um of tracker and 10 urad of joint noise, at default settings, the
// RCM error to the trocar centre stays within twice the noise-free figure (1.86x measured with
// the 0.7 s breath model; 2.01x with 0.6 s), and the safety net stays idle
TEST(CliDisturbance, TrackerAndJointNoiseCostAtMostTwiceTheNoiseFreeRcmError) {
  ScratchDir tmp("dist_noise_ratio");
  const std::string opts = "--quiet --no-plots --param 'expect={}' --param "
                           "control.incision_estimate=measured --param "
                           "'disturbance.trocar_motion.amplitude=[0, 0, 0.006]' --param "
                           "disturbance.trocar_motion.frequency=0.25";
  const CommandResult clean = runShipped("default.yaml", opts, tmp / "clean", tmp);
  const CommandResult noisy = runShipped(
      "default.yaml",
      opts + " --param sensing.trocar_noise_std=2e-5 --param sensing.joint_noise_std=1e-5",
      tmp / "noisy", tmp);
  ASSERT_EQ(clean.status, 0) << clean.err;
  ASSERT_EQ(noisy.status, 0) << noisy.err;
  const std::string jc = readFile(tmp / "clean/metrics.json"), jn = readFile(tmp / "noisy/metrics.json");
  const char* rcm = "insertion.rcm_error_trocar_m.max";
  EXPECT_GT(jsonNumber(jn, rcm), jsonNumber(jc, rcm));  // the noise does cost something
  EXPECT_LE(jsonNumber(jn, rcm), 2.0 * jsonNumber(jc, rcm));
  EXPECT_EQ(jsonNumber(jn, "insertion.path_progress"), 1.0);
  EXPECT_EQ(jsonNumber(jn, "command.limited_steps"), 0.0);
  EXPECT_LE(jsonNumber(jn, "command.max_jerk_ratio"), 0.9);
}

// a physics step shorter than the control period: the wrist sensor reads the ring force over
// the whole period, not at its last physics step (which, read alone, held the ring's contact
// at one phase of its rattle and biased the estimate 0.17 mm: the tool then pushed the trocar)
TEST(CliDisturbance, TheMeasuredEstimateHoldsWithAPhysicsStepShorterThanThePeriod) {
  ScratchDir tmp("dist_halfstep");
  // the steps at the ring unsplit (physics.contact_substeps 1), so that the reading is made of
  // whole physics steps at the ring, whose rattle the period's mean must average
  const std::string opts = "--quiet --no-plots --param 'expect={}' --param "
                           "control.incision_estimate=measured --param 'trocar.normal=[0.5, 0, 0.866]' "
                           "--param physics.contact_substeps=1";
  const CommandResult full = runShipped("default.yaml", opts, tmp / "full", tmp);
  const CommandResult half =
      runShipped("default.yaml", opts + " --param physics.timestep=0.0005", tmp / "half", tmp);
  ASSERT_EQ(full.status, 0) << full.err;
  ASSERT_EQ(half.status, 0) << half.err;
  const std::string jf = readFile(tmp / "full/metrics.json"), jh = readFile(tmp / "half/metrics.json");
  const char* est = "insertion.incision_estimate_error_m.max";
  const char* disp = "insertion.trocar_displacement_m.max";
  EXPECT_GT(jsonNumber(jh, "insertion.trocar_force_n.max"), 0.0);  // the shaft meets the ring
  EXPECT_LE(jsonNumber(jh, est), 2.0 * jsonNumber(jf, est));
  EXPECT_LE(jsonNumber(jh, est), 20e-6);
  EXPECT_LE(jsonNumber(jh, disp), 1.5 * jsonNumber(jf, disp));
}

// the wrist sensor's noise has its own seeded stream: it changes the run, the same seed repeats
// it to the bit, and it is refused where no estimate reads it
TEST(CliDisturbance, WristForceNoiseIsSeededAndReadOnlyByTheMeasuredEstimate) {
  ScratchDir tmp("dist_wrist");
  const std::string opts = "--quiet --no-plots --param 'expect={}' --max-time 16";
  runShipped("breathing.yaml", opts, tmp / "plain", tmp);
  runShipped("breathing.yaml", opts + " --param sensing.wrist_force_noise_std=0.01", tmp / "a", tmp);
  runShipped("breathing.yaml", opts + " --param sensing.wrist_force_noise_std=0.01", tmp / "b", tmp);
  const std::string a = readFile(tmp / "a/timeseries.csv");
  ASSERT_GT(a.size(), 10000u);
  EXPECT_EQ(a, readFile(tmp / "b/timeseries.csv"));
  EXPECT_NE(a, readFile(tmp / "plain/timeseries.csv"));
  for (const char* key : {"sensing.wrist_force_noise_std=0.01", "sensing.wall_stiffness_scale=2",
                          "sensing.wrist_force_filter=0.1"}) {
    const CommandResult r = rcmsim(std::string("validate '") + RCMSIM_SCENARIO_DIR +
                                       "/breathing.yaml' --param control.incision_estimate=tracker"
                                       " --param " + key,
                                   tmp);
    EXPECT_EQ(r.status, 2) << key;
    EXPECT_NE(r.err.find("is read only with control.incision_estimate: measured"), std::string::npos)
        << r.err;
  }
  // the third-order tracker needs 4 control periods
  const CommandResult f = rcmsim(std::string("validate '") + RCMSIM_SCENARIO_DIR +
                                     "/breathing.yaml' --param sensing.trocar_filter=0.003",
                                 tmp);
  EXPECT_EQ(f.status, 2);
  EXPECT_NE(f.err.find("sensing.trocar_filter: 0.003 s must be at least 4 control periods"),
            std::string::npos) << f.err;
}

// a registration error of 5 mm sends the tip to a point beside the real port, where it rests
// on the trocar's ring: the approach cannot end. The stall watchdog ends the run with its
// reason (exit 3) one window (10 s) after the tip last came nearer, not at the duration with
// null statistics; with the watchdog off the run reaches its duration, never inserted
TEST(CliDisturbance, AnApproachThatCannotInsertEndsOnTheStallWatchdog) {
  ScratchDir tmp("dist_stall");
  const std::string opts =
      "--quiet --no-plots --param 'expect={}' --param 'disturbance.registration_error=[0.005, 0, 0]'";
  const CommandResult r = runShipped("default.yaml", opts, tmp / "s", tmp);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("watchdog: the approach stalled"), std::string::npos) << r.err;
  const std::string m = readFile(tmp / "s/metrics.json");
  EXPECT_NE(m.find("\"abort_reason\": \"watchdog: the approach stalled"), std::string::npos) << m;
  EXPECT_LE(jsonNumber(m, "sim_time_s"), 30.0);  // the duration is 40 s
  const CommandResult off = runShipped(
      "default.yaml", opts + " --param watchdog.approach_stall_time=0 --max-time 30", tmp / "o", tmp);
  EXPECT_NE(off.status, 3) << off.err;
  const std::string mo = readFile(tmp / "o/metrics.json");
  EXPECT_NE(mo.find("\"completed\": false"), std::string::npos) << mo;
  EXPECT_EQ(mo.find("approach stalled"), std::string::npos);
  // an approach that is merely slow is no stall: a quarter of the default approach gain still
  // reaches the insertion on the undisturbed scenario
  const CommandResult slow = runShipped(
      "default.yaml", "--quiet --no-plots --param 'expect={}' --max-time 60 --param control.approach_gain=0.25",
      tmp / "slow", tmp);
  EXPECT_NE(slow.status, 3) << slow.err;
  EXPECT_GT(jsonNumber(readFile(tmp / "slow/metrics.json"), "approach.duration_s"), 0.0);
}

// near the pivot the lateral path correction acts through the lever |ER|/|TR|: 10 urad of
// unfiltered joint noise ends the paper's law (path_lever_max 0) on the watchdog; the default
// lever of 2 lowers that gain there, and the run follows the whole path with the net idle.
// The servo lead is off here: it differentiates the plan, and unfiltered encoder noise in the
// plan takes it to the net on 3 steps of 27000 (the joint filter, on by default under joint
// noise, is what keeps that noise out; TheJointFilterCarriesTheRunThroughEncoderNoise)
TEST(CliDisturbance, TheLateralGainFallingNearThePivotKeepsEncoderNoiseOffTheNet) {
  ScratchDir tmp("dist_lever");
  const std::string opts = "--quiet --no-plots --param 'expect={}' --param sensing.joint_noise_std=1e-5"
                           " --param sensing.joint_filter_cutoff=0 --param control.servo_lead=false";
  const CommandResult lever = runShipped("default.yaml", opts, tmp / "l", tmp);
  EXPECT_EQ(lever.status, 0) << lever.err;
  const std::string m = readFile(tmp / "l/metrics.json");
  EXPECT_EQ(jsonNumber(m, "insertion.path_progress"), 1.0);
  EXPECT_EQ(jsonNumber(m, "command.limited_steps"), 0.0);
  const CommandResult paper =
      runShipped("default.yaml", opts + " --param control.path_lever_max=0", tmp / "p", tmp);
  EXPECT_EQ(paper.status, 3) << paper.err;
}

// with a noisy trocar reading the velocity fed forward comes from a tracker twice as slow
// (the default, the same run as setting it): the noise's velocity no longer drives the tool
// into the trocar, which stays within 0.1 mm of its anchor; fed from the pivot's own tracker
// it is pushed past that
// three times the paper's tissue speed on the sharp polyline (10 mm/s, measured estimate): the
// servos lag the plan by S qdd (S = Kv^-1 M, the coupled inertia over the servo gains), and
// the command's lead of as much (control.servo_lead, the default) keeps the RCM error within
// 25 um and the path error within 10 um RMS with the net idle; without it, neither holds
TEST(CliDisturbance, TheServoLeadHoldsTheRcmAtThreeTimesThePapersSpeed) {
  ScratchDir tmp("dist_servo_lead");
  const std::string opts = "--quiet --no-plots --param 'expect={}' --param control.v_tissue=0.01"
                           " --param control.incision_estimate=measured";
  ASSERT_EQ(runShipped("sharp_corners.yaml", opts, tmp / "lead", tmp).status, 0);
  ASSERT_EQ(runShipped("sharp_corners.yaml", opts + " --param control.servo_lead=false", tmp / "lag", tmp).status, 0);
  const std::string lead = readFile(tmp / "lead/metrics.json"), lag = readFile(tmp / "lag/metrics.json");
  EXPECT_EQ(jsonNumber(lead, "insertion.path_progress"), 1.0);
  EXPECT_LE(jsonNumber(lead, "insertion.rcm_error_m.max"), 25e-6);
  EXPECT_LE(jsonNumber(lead, "insertion.path_error_m.rms"), 10e-6);
  EXPECT_EQ(jsonNumber(lead, "command.limited_steps"), 0.0);
  EXPECT_LE(jsonNumber(lead, "command.max_jerk_ratio"), 0.9);
  EXPECT_GT(jsonNumber(lag, "insertion.rcm_error_m.max"), 25e-6);
  EXPECT_GT(jsonNumber(lag, "insertion.path_error_m.rms"), 10e-6);
}

// 20 um of trocar-reading noise on breathing.yaml (5 mm at 0.25 Hz): the breath model, on by
// default with a noisy reading, averages the noise over 0.7 s without lagging the breath, where
// the polynomial trackers (ventilator_rate: 0) pass it to the pivot; a ventilator rate read 2 %
// off costs little (the doubled oscillator), and the trackers' keys are refused beside it
TEST(CliDisturbance, TheBreathModelKeepsTrackerNoiseOffThePivot) {
  ScratchDir tmp("dist_breath_model");
  const std::string opts = "--quiet --no-plots --param 'expect={}'";
  const std::string noisy = opts + " --param sensing.trocar_noise_std=2e-5";
  ASSERT_EQ(runShipped("breathing.yaml", opts, tmp / "clean", tmp).status, 0);
  ASSERT_EQ(runShipped("breathing.yaml", noisy, tmp / "breath", tmp).status, 0);
  ASSERT_EQ(runShipped("breathing.yaml", noisy + " --param sensing.ventilator_rate=0", tmp / "poly", tmp).status, 0);
  ASSERT_EQ(runShipped("breathing.yaml", noisy + " --param sensing.ventilator_rate=0.255", tmp / "off", tmp).status, 0);
  const std::string clean = readFile(tmp / "clean/metrics.json"), breath = readFile(tmp / "breath/metrics.json"),
                    poly = readFile(tmp / "poly/metrics.json"), off = readFile(tmp / "off/metrics.json");
  const char* rcm = "insertion.rcm_error_trocar_m.max";
  EXPECT_LE(jsonNumber(breath, rcm), 2.0 * jsonNumber(clean, rcm));
  EXPECT_LE(jsonNumber(breath, rcm), 0.5 * jsonNumber(poly, rcm));
  EXPECT_LE(jsonNumber(off, rcm), 1.25 * jsonNumber(breath, rcm));
  EXPECT_LE(jsonNumber(breath, "insertion.trocar_displacement_m.max"),
            jsonNumber(poly, "insertion.trocar_displacement_m.max"));
  for (const std::string* m : {&breath, &off}) {
    EXPECT_EQ(jsonNumber(*m, "command.limited_steps"), 0.0);
    EXPECT_LE(jsonNumber(*m, "command.max_jerk_ratio"), 0.9);
  }
  const CommandResult refused =
      runShipped("breathing.yaml", noisy + " --param sensing.trocar_feedforward_filter=0.1", tmp / "r", tmp);
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("sensing.trocar_feedforward_filter: is not used with the breath model"),
            std::string::npos)
      << refused.err;
}

TEST(CliDisturbance, WithoutTheBreathModelTheSlowerFeedForwardTrackerKeepsNoiseFromPushingTheTrocar) {
  ScratchDir tmp("dist_feedforward");
  const std::string opts = "--quiet --no-plots --param 'expect={}' --param sensing.trocar_noise_std=2e-5 "
                           "--param sensing.ventilator_rate=0";
  ASSERT_EQ(runShipped("breathing.yaml", opts, tmp / "d", tmp).status, 0);
  ASSERT_EQ(runShipped("breathing.yaml", opts + " --param sensing.trocar_feedforward_filter=0.05", tmp / "e", tmp).status, 0);
  ASSERT_EQ(runShipped("breathing.yaml", opts + " --param sensing.trocar_feedforward_filter=0.025", tmp / "f", tmp).status, 0);
  EXPECT_EQ(readFile(tmp / "d/timeseries.csv"), readFile(tmp / "e/timeseries.csv"));
  EXPECT_LE(jsonNumber(readFile(tmp / "d/metrics.json"), "insertion.trocar_displacement_m.max"), 1e-4);
  EXPECT_GT(jsonNumber(readFile(tmp / "f/metrics.json"), "insertion.trocar_displacement_m.max"), 1e-4);
}

// the kinematic joint plant integrates q += T qd exactly, so the CSV shows which command was
// applied: with sensing.command_delay k, q(n+1) - q(n) = T qd_cmd(n - k), and q rests at first
TEST(CliDisturbance, ACommandDelayOfKPeriodsShiftsTheAppliedCommandByExactlyKSteps) {
  ScratchDir tmp("dist_delay");
  const int k = 3;
  const double T = 0.1;  // paper_replication.yaml's control period
  runShipped("paper_replication.yaml",
             "--quiet --no-plots --max-time 3 --param kinematic.integration=joint --param "
             "sensing.command_delay=" + std::to_string(k),
             tmp / "out", tmp);
  std::istringstream csv(readFile(tmp / "out/timeseries.csv"));
  std::string line;
  std::getline(csv, line);
  const std::size_t q1 = columnIndex(line, "q1_rad"), qd1 = columnIndex(line, "qd_cmd1_rad_s");
  std::vector<std::vector<double>> q, qd;
  while (std::getline(csv, line)) {
    const std::vector<std::string> f = splitCsv(line);
    std::vector<double> qr, qdr;
    for (int j = 0; j < 7; ++j) {
      qr.push_back(std::stod(f[q1 + j]));
      qdr.push_back(std::stod(f[qd1 + j]));
    }
    q.push_back(qr);
    qd.push_back(qdr);
  }
  ASSERT_GE(q.size(), 25u);
  double worst = 0.0, worst_undelayed = 0.0;
  for (std::size_t n = 0; n + 1 < q.size(); ++n) {
    for (int j = 0; j < 7; ++j) {
      const double applied = (q[n + 1][j] - q[n][j]) / T;
      const double expected = n < static_cast<std::size_t>(k) ? 0.0 : qd[n - k][j];
      worst = std::max(worst, std::abs(applied - expected));
      worst_undelayed = std::max(worst_undelayed, std::abs(applied - qd[n][j]));
    }
  }
  EXPECT_LT(worst, 1e-12);         // rounding of q (~1e-16 rad) over T
  EXPECT_GT(worst_undelayed, 1e-6);  // and it is not the command of the same step
}

// 10 urad of joint noise (an encoder's) ends the unfiltered run on the force watchdog near the
// pivot; the joint filter keeps the path task's correction off the noise, and it is on by
// default whenever the joints are noisy (the same run as sensing.joint_filter_cutoff: 5)
TEST(CliDisturbance, TheJointFilterCarriesTheRunThroughEncoderNoise) {
  ScratchDir tmp("dist_joint_filter");
  const std::string opts = "--quiet --no-plots --param 'expect={}' --param sensing.joint_noise_std=1e-5";
  const CommandResult raw = runShipped(
      "default.yaml", opts + " --param sensing.joint_filter_cutoff=0 --param control.path_lever_max=0",
      tmp / "raw", tmp);
  EXPECT_EQ(raw.status, 3) << raw.err;
  const CommandResult filtered = runShipped("default.yaml", opts, tmp / "f", tmp);
  EXPECT_EQ(filtered.status, 0) << filtered.err;
  const CommandResult explicit_5 =
      runShipped("default.yaml", opts + " --param sensing.joint_filter_cutoff=5", tmp / "e", tmp);
  EXPECT_EQ(explicit_5.status, 0) << explicit_5.err;
  EXPECT_EQ(readFile(tmp / "f/timeseries.csv"), readFile(tmp / "e/timeseries.csv"));
  const std::string m = readFile(tmp / "f/metrics.json");
  EXPECT_EQ(jsonNumber(m, "insertion.path_progress"), 1.0);
  EXPECT_EQ(jsonNumber(m, "command.limited_steps"), 0.0);
  EXPECT_LT(jsonNumber(m, "insertion.rcm_error_m.max"), 1e-5);
}

// the tracked trocar's reading noise reaches the pivot through the tracker, not one reading
// at a time: 20 um of it under breathing still meets the targets
TEST(CliDisturbance, TheTrocarTrackerKeepsReadingNoiseOffThePivot) {
  ScratchDir tmp("dist_trocar_noise");
  const CommandResult r = runShipped(
      "breathing.yaml", "--quiet --no-plots --param sensing.trocar_noise_std=2e-5", tmp / "o", tmp);
  const std::string m = readFile(tmp / "o/metrics.json");
  EXPECT_EQ(jsonNumber(m, "insertion.path_progress"), 1.0) << r.err;
  EXPECT_LE(jsonNumber(m, "insertion.rcm_error_trocar_m.max"), 1e-4);
  EXPECT_LE(jsonNumber(m, "insertion.trocar_force_n.max"), 0.5);
}

TEST(CliDisturbance, DisturbancesTheKinematicPlantCannotHaveAreRefused) {
  ScratchDir tmp("dist_bad");
  const CommandResult a = rcmsim(std::string("validate '") + RCMSIM_SCENARIO_DIR +
                                     "/paper_replication.yaml' --param "
                                     "'disturbance.trocar_motion.amplitude=[0, 0, 0.005]'",
                                 tmp);
  EXPECT_EQ(a.status, 2);
  EXPECT_NE(a.err.find("disturbance.trocar_motion.amplitude: needs mode: dynamic"), std::string::npos) << a.err;
  const CommandResult b = rcmsim(std::string("validate '") + RCMSIM_SCENARIO_DIR +
                                     "/breathing.yaml' --param sensing.trocar_delay=0.0015",
                                 tmp);
  EXPECT_EQ(b.status, 2);
  EXPECT_NE(b.err.find("sensing.trocar_delay: 0.0015 s must be a whole number of control.period"),
            std::string::npos) << b.err;
  const CommandResult c = rcmsim(std::string("validate '") + RCMSIM_SCENARIO_DIR +
                                     "/default.yaml' --param sensing.trocar_noise_std=1e-4",
                                 tmp);
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find("is read only with control.incision_estimate: measured or tracker"), std::string::npos) << c.err;
}

}  // namespace
}  // namespace rcmsim::testing
