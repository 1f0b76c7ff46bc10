// `rcmsim run`, `rcmsim validate`, `rcmsim render` and `rcmsim info`.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "rcmsim/app/arg_parser.hpp"
#include "rcmsim/app/commands.hpp"
#include "rcmsim/app/folder_run.hpp"
#include "rcmsim/app/plot_collector.hpp"
#include "rcmsim/app/run_folder.hpp"
#include "rcmsim/app/html_report.hpp"
#include "rcmsim/app/interrupt.hpp"
#include "rcmsim/scenario/scenario_yaml.hpp"
#include "rcmsim/app/scenario_input.hpp"
#include "rcmsim/app/video_observer.hpp"
#include "rcmsim/plot/gnuplot.hpp"
#include "rcmsim/render/scene_decor.hpp"
#include "rcmsim/render/snapshot.hpp"
#include "rcmsim/render/video_config.hpp"
#include "rcmsim/run/atomic_file.hpp"
#include "rcmsim/run/exit_code.hpp"
#include "rcmsim/run/run_outcome.hpp"
#include "rcmsim/run/model_paths.hpp"
#include "rcmsim/run/runner.hpp"
#include "rcmsim/scenario/geometry_warnings.hpp"
#include "rcmsim/scenario/path_points.hpp"
#include "rcmsim/sim/world_loader.hpp"
#include "rcmsim/sim/world_summary.hpp"

namespace fs = std::filesystem;

namespace rcmsim::app {
namespace {

// keeps the last sample's joint angles and data, for `render`
class LastSample : public run::StepObserver {
 public:
  void onStep(const run::StepSample& s) override {
    t_s = s.t_s;
    q = *s.truth.q;
    plant = s.plant;
    overlay = overlayOf(s);
  }
  double t_s{0.0};
  control::JointVector q;
  sim::DynamicPlant* plant{nullptr};
  render::OverlayState overlay;
};

}  // namespace

int runCommand(const Args& raw) {
  installInterruptHandlers();  // from the first instruction: start-up included
  ParsedArgs a;
  try {
    a = parseCommandArgs("run", raw);
    if (a.positional.size() != 1) throw UsageError("run needs exactly one SCENARIO file (see --help)");
    if (!a.value("--max-steps").empty()) parsePositiveInt(a.value("--max-steps"), "--max-steps");
  } catch (const UsageError& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kUsage);
  }
  const std::string scenario_path = a.positional[0];

  // every check that needs no output happens before the output folder is touched
  std::unique_ptr<run::Runner> runner;
  FolderRunOptions fo;
  try {
    const scenario::Scenario s = loadScenarioArgs(scenario_path, a.all("--param"));
    fo.video = (s.output.video || a.has("--video")) && !a.has("--no-video");
    fo.plots = s.output.plots && !a.has("--no-plots");
    if (!a.value("--max-time").empty()) {
      fo.max_time = parseDouble(a.value("--max-time"), "--max-time");
      if (!(*fo.max_time > 0.0)) throw UsageError("--max-time " + a.value("--max-time") + " must be > 0 s");
    }
    if (!a.value("--max-steps").empty()) {
      fo.max_steps = parsePositiveInt(a.value("--max-steps"), "--max-steps");
    }
    if (!a.value("--max-csv-bytes").empty()) {
      fo.max_csv_bytes =
          static_cast<double>(parsePositiveInt(a.value("--max-csv-bytes"), "--max-csv-bytes"));
    }
    run::checkStepBudget(s, fo.max_time, fo.max_steps);
    fo.out_dir = a.value("--out", "runs/" + s.name);
    checkOutputFolderUsable(fo.out_dir);
    runner = std::make_unique<run::Runner>(s, a.value("--model-dir"));
    checkFolderRun(*runner, fo);
  } catch (const std::exception& e) {
    return failBeforeRun(e);
  }

  // a signal during the start-up (loading the arm, compiling the world): nothing was written
  if (interrupted()) {
    printError("interrupted by signal " + std::to_string(interruptSignal()) +
               " before the run started: nothing written");
    return interruptExitCode();
  }
  // what the URDF lacked or the model replaced (missing meshes, stand-in masses): one line each
  for (const std::string& w : runner->robot().warnings) std::fprintf(stderr, "rcmsim: %s\n", w.c_str());
  for (const std::string& w : scenario::geometryWarnings(runner->scenario())) {
    std::fprintf(stderr, "rcmsim: %s\n", w.c_str());
  }
  fo.progress = !a.has("--quiet") && isatty(STDERR_FILENO);
  fo.stop = interruptFlag();
  run::RunMetrics m;
  try {
    m = runToFolder(*runner, fo);
  } catch (const FolderError& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kBadInput);
  } catch (const std::exception& e) {
    printError(std::string("run failed: ") + e.what());
    return run::toInt(run::ExitCode::kAborted);
  }
  const std::string out_dir = fo.out_dir;

  if (a.has("--quiet")) {
    // one line: how it ended, the headline figure, where the outputs are
    if (m.reached_insertion) {
      std::printf("%s: %s, RCM max %.3g m, path RMS %.3g m -> %s/\n", m.scenario.c_str(),
                  m.completed ? m.end_reason.c_str() : ("ABORTED: " + m.abort_reason).c_str(),
                  m.rcm_error_m.max(), m.path_error_m.rms(), out_dir.c_str());
    } else {
      std::printf("%s: %s, insertion not reached -> %s/\n", m.scenario.c_str(),
                  m.completed ? m.end_reason.c_str() : ("ABORTED: " + m.abort_reason).c_str(), out_dir.c_str());
    }
  } else {
    std::fputs(run::metricsSummary(m).c_str(), stdout);
    std::printf("  outputs   : %s/\n", out_dir.c_str());
  }
  if (!m.completed && m.abort_reason == "interrupted") {
    printError("run interrupted by signal " + std::to_string(interruptSignal()) +
               ": metrics.json and timeseries.csv hold the run up to then");
    return interruptExitCode();
  }
  const run::RunOutcome outcome = run::outcomeOf(m);
  if (outcome.code == run::ExitCode::kAborted) {
    printError("run aborted: " + outcome.summary());
  } else {
    for (const auto& r : outcome.reasons) printError(scenario_path + ": " + r);
  }
  return run::toInt(outcome.code);
}

int validateCommand(const Args& raw) {
  ParsedArgs a;
  try {
    a = parseCommandArgs("validate", raw);
    if (a.positional.size() != 1) throw UsageError("validate needs exactly one SCENARIO file");
    if (!a.value("--max-steps").empty()) parsePositiveInt(a.value("--max-steps"), "--max-steps");
  } catch (const UsageError& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kUsage);
  }
  try {
    const scenario::Scenario s = loadScenarioArgs(a.positional[0], a.all("--param"));
    run::checkStepBudget(s, std::nullopt,
                         a.value("--max-steps").empty()
                             ? run::kDefaultMaxControlSteps
                             : parsePositiveInt(a.value("--max-steps"), "--max-steps"));
    run::Runner runner(s, a.value("--model-dir"));
    runner.worldModel();
    for (const std::string& w : runner.robot().warnings) std::fprintf(stderr, "rcmsim: %s\n", w.c_str());
    for (const std::string& w : scenario::geometryWarnings(s)) std::fprintf(stderr, "rcmsim: %s\n", w.c_str());
    // what `run` would check before writing anything: gnuplot for the figures, the video
    // settings and ffmpeg
    if (s.output.plots) plot::findGnuplot();
    if (s.output.video) {
      checkVideoBudget(s, s.duration);
      const render::VideoConfig vc = videoConfigFor(s);
      vc.validate();
      for (const auto& cam : {vc.camera, vc.closeup_camera}) cam.validateAgainst(runner.worldModel().get());
      render::findExecutable("ffmpeg");
    }
    std::printf("%s: ok (%s, %s mode, path %.4f m, %zu points)\n", a.positional[0].c_str(),
                s.name.c_str(), scenario::toString(s.mode), runner.path().length(),
                runner.path().size());
    return 0;
  } catch (const std::exception& e) {
    return failBeforeRun(e);
  }
}

int renderCommand(const Args& raw) {
  ParsedArgs a;
  double at = 0.0;
  try {
    a = parseCommandArgs("render", raw);
    if (a.positional.size() != 1) throw UsageError("render needs exactly one SCENARIO file");
    if (a.value("--out").empty()) throw UsageError("render needs --out FRAME.png");
    if (a.value("--at").empty()) throw UsageError("render needs --at SECONDS (the sim time of the frame)");
    at = parseDouble(a.value("--at"), "--at");
    if (at < 0.0) throw UsageError("--at: must be >= 0 s");
    const std::string out = a.value("--out");
    const std::string ext = fs::path(out).extension().string();
    if (ext != ".png" && ext != ".PNG") {
      throw UsageError("--out " + out + ": render writes PNG images; name the file *.png");
    }
    try {
      (void)run::resolveOutputFile(out);  // a device, pipe or folder is refused before the run
    } catch (const run::OutputPathError& e) {
      throw UsageError(std::string("--out: ") + e.what());
    }
  } catch (const UsageError& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kUsage);
  }
  // a symbolic link is followed: its target gets the frame
  const std::string png = run::resolveOutputFile(a.value("--out"));
  try {
    const scenario::Scenario s = loadScenarioArgs(a.positional[0], a.all("--param"));
    const fs::path parent = fs::absolute(png).parent_path();
    checkOutputFolderUsable(parent.string());
    run::Runner runner(s, a.value("--model-dir"));
    const render::VideoConfig vc = videoConfigFor(s);
    vc.validate();
    vc.camera.validateAgainst(runner.worldModel().get());

    LastSample last;
    run::RunOptions opt;
    opt.max_sim_time = at;
    opt.observer = &last;
    const run::RunMetrics m = runner.run(opt);
    PoseView view(runner.worldModel());
    mjData* d = last.plant ? last.plant->data() : view.pose(last.q, last.t_s);
    render::SceneDecor decor;
    decor.setReferencePath(scenario::pathPointsWorld(s));
    decor.setIncisionPoint(s.trocar.position);
    // a run that ended before --at (path end, duration) has no frame there: say so, draw none
    if (m.completed && last.t_s + 0.5 * s.control.period < at) {
      char end[64];
      std::snprintf(end, sizeof end, "%.3f", last.t_s);
      printError("--at " + a.value("--at") + " s is past the end of the run (it ended at t = " +
                 end + " s: " + m.end_reason + ")");
      return run::toInt(run::ExitCode::kUsage);
    }
    render::renderSnapshot(runner.worldModel().get(), d, vc.camera, &last.overlay, vc.width, vc.height, png, &decor);
    std::printf("%s: frame at t = %.3f s (%s)%s\n", png.c_str(), last.t_s, last.overlay.phase,
                m.completed ? "" : " [run aborted before --at]");
    return 0;
  } catch (const std::exception& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kBadInput);
  }
}

}  // namespace rcmsim::app
