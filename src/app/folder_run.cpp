#include "rcmsim/app/folder_run.hpp"

#include <algorithm>
#include <memory>
#include <vector>

#include "rcmsim/app/plot_collector.hpp"
#include "rcmsim/app/run_folder.hpp"
#include "rcmsim/app/scenario_input.hpp"
#include "rcmsim/app/video_observer.hpp"
#include "rcmsim/plot/gnuplot.hpp"
#include "rcmsim/render/video_config.hpp"
#include "rcmsim/render/video_encoder.hpp"
#include "rcmsim/scenario/path_points.hpp"

namespace rcmsim::app {
namespace {

// fans one step out to several observers
class ObserverList : public run::StepObserver {
 public:
  void add(run::StepObserver* o) {
    if (o) list_.push_back(o);
  }
  void onStep(const run::StepSample& s) override {
    for (auto* o : list_) o->onStep(s);
  }
  bool empty() const { return list_.empty(); }

 private:
  std::vector<run::StepObserver*> list_;
};

double endTime(const scenario::Scenario& s, const FolderRunOptions& o) {
  return o.max_time ? std::min(*o.max_time, s.duration) : s.duration;
}

}  // namespace

void checkFolderRun(run::Runner& runner, const FolderRunOptions& o) {
  const scenario::Scenario& s = runner.scenario();
  run::checkStepBudget(s, o.max_time, o.max_steps);
  checkCsvBudget(s, endTime(s, o), runner.robot().arm.dof, o.max_csv_bytes);
  checkOutputFolderUsable(o.out_dir);
  if (o.plots) plot::findGnuplot();
  if (o.video) {
    checkVideoBudget(s, endTime(s, o));
    const render::VideoConfig vc = videoConfigFor(s);
    vc.validate();
    for (const auto& cam : {vc.camera, vc.closeup_camera}) cam.validateAgainst(runner.worldModel().get());
    render::findExecutable("ffmpeg");
  }
}

run::RunMetrics runToFolder(run::Runner& runner, const FolderRunOptions& o) {
  const scenario::Scenario& s = runner.scenario();
  const RunFolder folder(o.out_dir);
  try {
    folder.prepare();
  } catch (const std::exception& e) {
    throw FolderError(e.what());
  }

  // observers: plots and video
  const long long expected_steps = static_cast<long long>(endTime(s, o) / s.control.period) + 1;
  ObserverList observers;
  std::unique_ptr<PlotCollector> collector;
  if (o.plots) {
    collector = std::make_unique<PlotCollector>(expected_steps);
    observers.add(collector.get());
  }
  std::unique_ptr<VideoObserver> recorder;
  if (o.video) {
    try {
      recorder = std::make_unique<VideoObserver>(runner.worldModel(), videoConfigFor(s),
                                                 o.out_dir + "/video.mp4",
                                                 scenario::pathPointsWorld(s), s.trocar.position);
    } catch (const std::exception& e) {
      throw FolderError(e.what());
    }
    observers.add(recorder.get());
  }

  run::RunOptions opt;
  opt.out_dir = o.out_dir;
  opt.progress = o.progress;
  opt.max_sim_time = o.max_time;
  opt.max_steps = o.max_steps;
  opt.observer = observers.empty() ? nullptr : &observers;
  opt.stop = o.stop;
  opt.rows = o.rows;
  opt.command = o.command;

  run::RunMetrics m;
  try {
    m = runner.run(opt);
    // the video is closed whatever happened, so that what was recorded stays playable; an
    // encoder that failed on its last frames fails the run like one that failed mid-run
    if (recorder) {
      try {
        recorder->finish();
      } catch (const std::exception& e) {
        if (m.completed) {
          m.completed = false;
          m.end_reason = "abort";
          m.abort_reason = std::string("output failed: ") + e.what();
        }
      }
    }
    if (collector) folder.writeFigures(*collector, s);
    folder.writeResults(s, &m);
  } catch (...) {
    if (recorder) {
      try {
        recorder->finish();
      } catch (...) {
      }
    }
    throw;
  }
  return m;
}

}  // namespace rcmsim::app
