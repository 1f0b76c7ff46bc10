// Runs one scenario to its end: a Simulation stepped to done, with its CSV, observers and timing.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "rcmsim/control/control_stack.hpp"
#include "rcmsim/run/robot_setup.hpp"
#include "rcmsim/run/run_metrics.hpp"
#include "rcmsim/run/simulation.hpp"
#include "rcmsim/run/simulation_setup.hpp"
#include "rcmsim/run/step_sample.hpp"
#include "rcmsim/run/timeseries_writer.hpp"
#include "rcmsim/scenario/scenario.hpp"

namespace rcmsim::run {

/// Receives each row the run logs (every output.log_every-th step), as timeseries.csv would
/// hold it; the Python API keeps them in memory.
class TimeseriesSink {
 public:
  virtual ~TimeseriesSink() = default;
  virtual void onRow(const TimeseriesRow& row) = 0;
};

/// Gives each step's command from outside the simulation (a Python controller): called with
/// step k's observation, it returns qd_cmd (rad/s, one per joint), which the simulation scores
/// through the scenario's command limits (Simulation::step(qd_cmd)). An exception it throws
/// ends the run there, with abort_reason "controller failed: <what>".
class CommandSource {
 public:
  virtual ~CommandSource() = default;
  virtual const control::JointVector& command(const Observation& observation) = 0;
};

/// Options of Runner::run() that are not part of the scenario.
struct RunOptions {
  std::string out_dir;            ///< folder for timeseries.csv and metrics.json; empty: no files
  bool progress{false};           ///< print a progress line on stderr
  std::optional<double> max_sim_time;  ///< s, stop earlier than `duration` (tests, previews)
  StepObserver* observer{nullptr};  ///< optional, not owned
  long long max_steps{kDefaultMaxControlSteps};  ///< the step budget (checkStepBudget())
  /// polled once per control step: non-zero ends the run there, with abort_reason "interrupted"
  /// (the CSV and the observers are closed as after any abort); not owned, may be null
  const std::atomic<int>* stop{nullptr};
  TimeseriesSink* rows{nullptr};   ///< optional, not owned: the logged rows, CSV or not
  CommandSource* command{nullptr};  ///< optional, not owned: commands from outside
};

/// Runs one scenario to its end: the step budget, the CSV, the observers, the progress line and
/// the timing around a Simulation, `while (!sim.done()) sim.step();`. The constructor does every
/// check that needs no output (the scenario against the arm, the path, the world model in
/// dynamic mode) and throws on bad input, so that nothing is written for a bad scenario. run()
/// may be called once. See Simulation for what one step is.
class Runner {
 public:
  /// Builds the Simulation (see Simulation::Simulation for the arguments and what it throws).
  explicit Runner(const scenario::Scenario& scenario, const std::string& model_dir = "",
                  sim::MjModelShared world = nullptr, const ControllerFactory& factory = {},
                  std::shared_ptr<const RobotSetup> robot = nullptr);
  ~Runner();
  Runner(const Runner&) = delete;
  Runner& operator=(const Runner&) = delete;

  /// Runs the scenario and returns its metrics (expect already evaluated): start(), advance()
  /// until it returns false, finish().
  RunMetrics run(const RunOptions& options);

  /// run() one step at a time, for a loop that is not the runner's (a viewer's frame loop):
  /// start() checks the step budget and opens the CSV (std::logic_error on a second run);
  /// advance() runs one control step with its CSV row and observer, and returns false once the
  /// run is over (the simulation done, stopped, an observer failed); finish() ends the run
  /// (one not over is aborted with abort_reason "stopped before its end"), closes the CSV and
  /// returns the metrics. The same steps give the same bytes as run().
  void start(const RunOptions& options);
  bool advance();
  RunMetrics finish();
  /// Drops a run in progress without results: its CSV's temporary file is removed and its
  /// options (observer, sinks) are forgotten; advance() and finish() then throw
  /// std::logic_error. No-op without a run in progress.
  void abandon();

  /// The simulation it steps.
  Simulation& simulation() { return sim_; }
  /// The MuJoCo world of the scenario (loaded on first use in kinematic mode).
  sim::MjModelShared worldModel() { return sim_.worldModel(); }
  /// The reference path in the world (m).
  const control::Path& path() const { return sim_.path(); }
  /// The controller.
  const control::Controller& controller() const { return sim_.controller(); }
  /// The scenario.
  const scenario::Scenario& scenario() const { return sim_.scenario(); }
  /// The models folder used.
  const std::string& modelDir() const { return sim_.modelDir(); }
  /// The arm: its description, placement, start configuration and generated MJCF.
  const RobotSetup& robot() const { return sim_.robot(); }

 private:
  struct Pass;
  Simulation sim_;
  bool ran_{false};
  std::unique_ptr<Pass> pass_;
};

/// The CSV row of a step (timeseries.csv, docs/outputs.md): the truth's errors and poses, the
/// controller's phase, status and command, and its own view in the belief_* columns.
void fillTimeseriesRow(const StepSample& sample, TimeseriesRow& row);

}  // namespace rcmsim::run
