// rcmsim.run and the commands behind sweep and compare: the library's Runner (and the command
// line's own commands), with the GIL released while C++ works.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>

#include "bindings.hpp"
#include "rcmsim/app/commands.hpp"
#include "rcmsim/app/folder_run.hpp"
#include "rcmsim/run/run_outcome.hpp"
#include "rcmsim/run/runner.hpp"
#include "rcmsim/run/timeseries_writer.hpp"

namespace rcmsim::python {
namespace {

std::atomic<int> g_signal{0};
extern "C" void onSignal(int signo) { g_signal.store(signo, std::memory_order_relaxed); }

// SIGINT and SIGTERM set a flag that the run polls, for as long as it lives; Python's own
// handlers come back afterwards (and KeyboardInterrupt is raised by the caller)
class SignalScope {
 public:
  explicit SignalScope(bool active) : active_(active) {
    g_signal.store(0);
    if (!active_) return;
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~SignalScope() {
    if (!active_) return;
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  SignalScope(const SignalScope&) = delete;
  SignalScope& operator=(const SignalScope&) = delete;

 private:
  bool active_;
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

// the logged rows in memory: row-major, TimeseriesWriter::rowValues()'s columns
class Rows final : public run::TimeseriesSink {
 public:
  explicit Rows(int dof, long long expected) : columns_(run::TimeseriesWriter::columnCount(dof)) {
    data_.reserve(static_cast<std::size_t>(std::min<long long>(expected, 2000000)) *
                  static_cast<std::size_t>(columns_));
  }
  void onRow(const run::TimeseriesRow& row) override {
    const std::size_t at = data_.size();
    data_.resize(at + static_cast<std::size_t>(columns_));
    run::TimeseriesWriter::rowValues(row, data_.data() + at);
  }
  py::array_t<double> array() const {
    const py::ssize_t n = static_cast<py::ssize_t>(data_.size()) / columns_;
    py::array_t<double> a({n, static_cast<py::ssize_t>(columns_)});
    std::memcpy(a.mutable_data(), data_.data(), data_.size() * sizeof(double));
    return a;
  }

 private:
  int columns_;
  std::vector<double> data_;
};

// a Python controller: obj.step(obs) -> qd_cmd each step (called with the GIL); its exception,
// or a command that is not dof finite numbers, ends the run and is raised once it has ended
class PythonController final : public run::CommandSource {
 public:
  PythonController(py::object controller, run::Simulation& sim)
      : controller_(std::move(controller)), sim_(sim), qd_(sim.robot().arm.dof) {}
  const control::JointVector& command(const run::Observation& o) override {
    py::gil_scoped_acquire gil;
    try {
      const py::object obs = makeObservation(sim_, o);
      const py::object out = controller_.attr("step")(obs);
      qd_ = commandFromPython(out, sim_.robot().arm.dof);
    } catch (py::error_already_set& e) {
      error_ = std::make_unique<py::error_already_set>(std::move(e));
      throw std::runtime_error(py::str(error_->value()).cast<std::string>());
    } catch (const py::builtin_exception& e) {
      // a bad command (ValueError): raised as such once the run has ended
      e.set_error();
      error_ = std::make_unique<py::error_already_set>();
      throw std::runtime_error(e.what());
    }
    return qd_;
  }
  // re-raises what the controller raised, if it did
  void raiseIfFailed() {
    if (error_) {
      std::unique_ptr<py::error_already_set> e = std::move(error_);
      e->restore();
      throw py::error_already_set();
    }
  }

 private:
  py::object controller_;
  run::Simulation& sim_;
  control::JointVector qd_;
  std::unique_ptr<py::error_already_set> error_;
};

py::dict runScenario(const scenario::Scenario& s, const std::string& out, bool video, bool plots,
                     std::optional<double> max_time, const py::object& controller,
                     const std::string& model_dir, bool handle_signals, bool progress,
                     double max_csv_bytes) {
  if (video && out.empty()) throw py::value_error("video=True needs out=DIR, where video.mp4 goes");
  if (plots && out.empty()) throw py::value_error("plots=True needs out=DIR, where the figures go");
  if (max_time && !(*max_time > 0.0)) {
    throw py::value_error("max_time " + std::to_string(*max_time) + " must be > 0 s");
  }
  run::Runner runner(s, model_dir);
  std::unique_ptr<PythonController> python;
  if (!controller.is_none()) {
    python = std::make_unique<PythonController>(controller, runner.simulation());
    controller.attr("reset")(controllerInfo(runner.simulation()));
  }
  const double t_end = max_time ? std::min(*max_time, s.duration) : s.duration;
  Rows rows(runner.robot().arm.dof,
            static_cast<long long>(t_end / s.control.period / s.output.log_every) + 2);
  run::RunMetrics m;
  int signal_seen = 0;
  {
    py::gil_scoped_release release;
    SignalScope signals(handle_signals);
    if (out.empty()) {
      run::RunOptions opt;
      opt.max_sim_time = max_time;
      opt.rows = &rows;
      opt.command = python.get();
      opt.stop = &g_signal;
      opt.progress = progress;
      m = runner.run(opt);
    } else {
      app::FolderRunOptions fo;
      fo.out_dir = out;
      fo.video = video;
      fo.plots = plots;
      fo.max_time = max_time;
      fo.max_csv_bytes = max_csv_bytes;
      fo.progress = progress;
      fo.stop = &g_signal;
      fo.rows = &rows;
      fo.command = python.get();
      app::checkFolderRun(runner, fo);
      m = app::runToFolder(runner, fo);
    }
    signal_seen = g_signal.load();
  }
  if (python) python->raiseIfFailed();
  py::dict r;
  r["metrics_json"] = run::metricsToJson(m);
  r["columns"] = [&] {
    std::vector<std::string> names;
    std::stringstream h(run::TimeseriesWriter::header(runner.robot().arm.dof));
    std::string name;
    while (std::getline(h, name, ',')) names.push_back(name);
    return names;
  }();
  r["rows"] = rows.array();
  r["exit_code"] = signal_seen ? 128 + signal_seen : run::toInt(run::outcomeOf(m).code);
  r["interrupted"] = signal_seen != 0;
  r["summary"] = run::metricsSummary(m);
  return r;
}

// a command of the command line (sweep, compare), its stdout and stderr captured
py::tuple runCommandLine(const std::string& command, const std::vector<std::string>& args) {
  int code = 0;
  std::string out_text, err_text;
  {
    py::gil_scoped_release release;
    std::fflush(stdout);
    std::fflush(stderr);
    char out_name[] = "/tmp/rcmsim-py-outXXXXXX";
    char err_name[] = "/tmp/rcmsim-py-errXXXXXX";
    const int out_fd = mkstemp(out_name);
    const int err_fd = mkstemp(err_name);
    const int saved_out = dup(1), saved_err = dup(2);
    dup2(out_fd, 1);
    dup2(err_fd, 2);
    {
      // the command installs its own SIGINT/SIGTERM handlers (a flag its runs poll); Python's
      // come back afterwards
      struct sigaction old_int {}, old_term {};
      sigaction(SIGINT, nullptr, &old_int);
      sigaction(SIGTERM, nullptr, &old_term);
      try {
        if (command == "sweep") code = app::sweepCommand(args);
        else if (command == "compare") code = app::compareCommand(args);
        else code = 1;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "rcmsim: error: %s\n", e.what());
        code = 3;
      }
      sigaction(SIGINT, &old_int, nullptr);
      sigaction(SIGTERM, &old_term, nullptr);
    }
    std::fflush(stdout);
    std::fflush(stderr);
    dup2(saved_out, 1);
    dup2(saved_err, 2);
    close(saved_out);
    close(saved_err);
    const auto slurp = [](const char* name) {
      std::ifstream in(name);
      std::stringstream ss;
      ss << in.rdbuf();
      return ss.str();
    };
    out_text = slurp(out_name);
    err_text = slurp(err_name);
    close(out_fd);
    close(err_fd);
    unlink(out_name);
    unlink(err_name);
  }
  return py::make_tuple(code, out_text, err_text);
}

}  // namespace

void bindRuns(py::module_& m) {
  m.def("_run", &runScenario, py::arg("scenario"), py::arg("out"), py::arg("video"),
        py::arg("plots"), py::arg("max_time"), py::arg("controller"), py::arg("model_dir"),
        py::arg("handle_signals"), py::arg("progress"), py::arg("max_csv_bytes"));
  m.def("_command", &runCommandLine, py::arg("command"), py::arg("args"));
}

}  // namespace rcmsim::python
