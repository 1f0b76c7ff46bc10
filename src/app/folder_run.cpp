#include "rcmsim/app/folder_run.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>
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

struct FolderRun::Impl {
  Impl(run::Runner& r, const FolderRunOptions& o) : runner(r), options(o), folder(o.out_dir) {}
  run::Runner& runner;
  FolderRunOptions options;
  RunFolder folder;
  ObserverList observers;
  std::unique_ptr<PlotCollector> collector;
  std::unique_ptr<VideoObserver> recorder;
  bool finished{false};

  // the video is closed whatever happened, so that what was recorded stays playable
  void closeVideo() noexcept {
    if (!recorder) return;
    try {
      recorder->finish();
    } catch (...) {
    }
  }
};

FolderRun::FolderRun(run::Runner& runner, const FolderRunOptions& o)
    : impl_(std::make_unique<Impl>(runner, o)) {
  Impl& f = *impl_;
  const scenario::Scenario& s = runner.scenario();
  try {
    f.folder.prepare();
  } catch (const std::exception& e) {
    throw FolderError(e.what());
  }

  // observers: plots and video
  const long long expected_steps = static_cast<long long>(endTime(s, o) / s.control.period) + 1;
  if (o.plots) {
    f.collector = std::make_unique<PlotCollector>(expected_steps);
    f.observers.add(f.collector.get());
  }
  if (o.video) {
    try {
      f.recorder = std::make_unique<VideoObserver>(runner.worldModel(), videoConfigFor(s),
                                                   o.out_dir + "/video.mp4",
                                                   scenario::pathPointsWorld(s), s.trocar.position);
    } catch (const std::exception& e) {
      throw FolderError(e.what());
    }
    f.observers.add(f.recorder.get());
  }

  run::RunOptions opt;
  opt.out_dir = o.out_dir;
  opt.progress = o.progress;
  opt.max_sim_time = o.max_time;
  opt.max_steps = o.max_steps;
  opt.observer = f.observers.empty() ? nullptr : &f.observers;
  opt.stop = o.stop;
  opt.rows = o.rows;
  opt.command = o.command;
  try {
    runner.start(opt);
  } catch (...) {
    f.closeVideo();
    throw;
  }
}

FolderRun::~FolderRun() {
  if (impl_->finished) return;
  // unfinished: the run is dropped (no timeseries.csv, the runner keeps no pointer to the
  // observers that go with this object) and the video closed
  impl_->runner.abandon();
  impl_->closeVideo();
}

bool FolderRun::advance() { return impl_->runner.advance(); }

run::RunMetrics FolderRun::finish() {
  Impl& f = *impl_;
  if (f.finished) throw std::logic_error("FolderRun::finish() called twice");
  f.finished = true;
  const scenario::Scenario& s = f.runner.scenario();
  run::RunMetrics m;
  try {
    m = f.runner.finish();
    // an encoder that failed on its last frames fails the run like one that failed mid-run
    if (f.recorder) {
      try {
        f.recorder->finish();
      } catch (const std::exception& e) {
        if (m.completed) {
          m.completed = false;
          m.end_reason = "abort";
          m.abort_reason = std::string("output failed: ") + e.what();
        }
      }
    }
    if (f.collector) f.folder.writeFigures(*f.collector, s);
    f.folder.writeResults(s, &m);
  } catch (...) {
    f.closeVideo();
    throw;
  }
  return m;
}

run::RunMetrics runToFolder(run::Runner& runner, const FolderRunOptions& o) {
  FolderRun run(runner, o);
  while (run.advance()) {
  }
  return run.finish();
}

}  // namespace rcmsim::app
