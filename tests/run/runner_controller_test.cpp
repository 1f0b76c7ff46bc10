// The runner drives any control::Controller a factory builds: the shipped one through a
// delegate gives the same run to the bit, and a controller that emits a non-finite command
// ends the run as an abort, with finite, complete-looking nothing: every output says so.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "rcmsim/control/augmented_jacobian_law.hpp"
#include "rcmsim/control/control_stack.hpp"
#include "rcmsim/control/task_priority_law.hpp"
#include "rcmsim/control/weighted_law.hpp"
#include "rcmsim/run/runner.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"

namespace rcmsim::run {
namespace {

// forwards every call to the shipped controller; from step `poison_at` on, the command is NaN
class Delegate final : public control::Controller {
 public:
  Delegate(std::unique_ptr<control::Controller> inner, long long poison_at)
      : inner_(std::move(inner)), poison_at_(poison_at) {}
  const char* name() const override { return "delegate"; }
  void reset() override { inner_->reset(); }
  void step(const control::JointVector& q, control::ControlStepResult& out) override {
    inner_->step(q, out);
    if (++steps_ > poison_at_) out.qd_cmd[3] = std::numeric_limits<double>::quiet_NaN();
  }
  bool brake(control::ControlStepResult& out) override { return inner_->brake(out); }
  bool settling() const override { return inner_->settling(); }
  void setIncisionEstimate(const Eigen::Vector3d& p, const Eigen::Vector3d& v) override {
    inner_->setIncisionEstimate(p, v);
  }
  void setServoLag(const control::JointMatrix& S) override { inner_->setServoLag(S); }
  const Eigen::Vector3d& incisionPoint() const override { return inner_->incisionPoint(); }
  const Eigen::Vector3d& nominalIncisionPoint() const override { return inner_->nominalIncisionPoint(); }
  double pathDistance(const Eigen::Vector3d& p_W) const override { return inner_->pathDistance(p_W); }
  const control::Path& path() const override { return inner_->path(); }
  const control::ControllerConfig& config() const override { return inner_->config(); }
  long long steps() const { return steps_; }

 private:
  std::unique_ptr<control::Controller> inner_;
  long long poison_at_;
  long long steps_{0};
};

ControllerFactory delegateFactory(long long poison_at, Delegate** made) {
  return [poison_at, made](const ControllerContext& c) {
    auto d = std::make_unique<Delegate>(makeController(c), poison_at);
    *made = d.get();
    return d;
  };
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class RunnerController : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("rcmsim_runner_controller_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(RunnerController, AFactoryBuiltControllerRunsTheSameRunToTheBit) {
  const scenario::Scenario s = scenario::loadScenario(std::string(RCMSIM_SCENARIO_DIR) + "/default.yaml");
  RunOptions opt;
  opt.max_sim_time = 10.5;  // into the insertion
  opt.out_dir = (dir_ / "shipped").string();
  std::filesystem::create_directories(opt.out_dir);
  const RunMetrics shipped = Runner(s, RCMSIM_MODEL_DIR).run(opt);
  Delegate* d = nullptr;
  opt.out_dir = (dir_ / "delegate").string();
  std::filesystem::create_directories(opt.out_dir);
  Runner runner(s, RCMSIM_MODEL_DIR, nullptr, delegateFactory(1LL << 60, &d));  // owns *d
  const RunMetrics mine = runner.run(opt);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(mine.controller, "delegate");
  EXPECT_EQ(shipped.controller, "task_priority");
  EXPECT_EQ(d->steps(), mine.control_steps);
  EXPECT_TRUE(mine.reached_insertion);
  EXPECT_EQ(readFile((dir_ / "shipped/timeseries.csv").string()),
            readFile((dir_ / "delegate/timeseries.csv").string()));
  EXPECT_EQ(mine.rcm_error_m.max(), shipped.rcm_error_m.max());
}

TEST_F(RunnerController, ALawBuiltByHandGivesTheShippedMethodsRunToTheBit) {
  // laws are laws: the stack asks the law what differs (its return gain, its report form),
  // never which law it holds, so a law passed in by hand is the shipped method
  struct Method {
    const char* name;
    std::function<std::unique_ptr<control::InsertionLaw>()> make;
  };
  const std::vector<Method> methods = {
      {"task_priority", [] { return std::make_unique<control::TaskPriorityLaw>(); }},
      {"augmented_jacobian", [] { return std::make_unique<control::AugmentedJacobianLaw>(); }},
      {"weighted", [] { return std::make_unique<control::WeightedLaw>(); }}};
  for (const Method& method : methods) {
    for (const char* limits : {"enforce", "report"}) {
      SCOPED_TRACE(std::string(method.name) + " " + limits);
      const scenario::Scenario s = scenario::loadScenario(
          std::string(RCMSIM_SCENARIO_DIR) + "/default.yaml",
          {{"control.method", method.name}, {"control.limits", limits}});
      RunOptions opt;
      opt.max_sim_time = 13.0;  // 3 s into the insertion
      opt.out_dir = (dir_ / "shipped").string();
      std::filesystem::create_directories(opt.out_dir);
      const RunMetrics shipped = Runner(s, RCMSIM_MODEL_DIR).run(opt);
      opt.out_dir = (dir_ / "by_hand").string();
      std::filesystem::create_directories(opt.out_dir);
      const ControllerFactory by_hand = [&](const ControllerContext& c) {
        return std::make_unique<control::ControlStack>(c.arm, c.tool, c.path, c.p_WR, c.config,
                                                       method.make());
      };
      const RunMetrics mine = Runner(s, RCMSIM_MODEL_DIR, nullptr, by_hand).run(opt);
      EXPECT_TRUE(shipped.reached_insertion);
      EXPECT_EQ(mine.controller, shipped.controller);
      EXPECT_EQ(mine.rcm_error_m.max(), shipped.rcm_error_m.max());
      EXPECT_EQ(mine.path_error_m.max(), shipped.path_error_m.max());
      EXPECT_TRUE(readFile((dir_ / "shipped/timeseries.csv").string()) ==
                  readFile((dir_ / "by_hand/timeseries.csv").string()));
    }
  }
  // and the report form is the law's own option: without it the run is another one
  const scenario::Scenario s = scenario::loadScenario(
      std::string(RCMSIM_SCENARIO_DIR) + "/default.yaml", {{"control.limits", "report"}});
  RunOptions opt;
  opt.max_sim_time = 13.0;
  const RunMetrics paper = Runner(s, RCMSIM_MODEL_DIR).run(opt);
  const ControllerFactory linear = [](const ControllerContext& c) {
    control::TaskPriorityLaw::Options o;
    o.paper_report_twist = false;
    return std::make_unique<control::ControlStack>(c.arm, c.tool, c.path, c.p_WR, c.config,
                                                   std::make_unique<control::TaskPriorityLaw>(o));
  };
  const RunMetrics other = Runner(s, RCMSIM_MODEL_DIR, nullptr, linear).run(opt);
  EXPECT_NE(other.rcm_error_m.max(), paper.rcm_error_m.max());
}

TEST_F(RunnerController, ANonFiniteCommandAbortsTheRunInBothPlantModes) {
  for (const char* mode : {"dynamic", "kinematic"}) {
    SCOPED_TRACE(mode);
    const scenario::Scenario s = scenario::loadScenario(
        std::string(RCMSIM_SCENARIO_DIR) + "/default.yaml", {{"mode", mode}});
    Delegate* d = nullptr;
    RunOptions opt;
    opt.out_dir = (dir_ / mode).string();
    std::filesystem::create_directories(opt.out_dir);
    const long long poison_at = 500;
    Runner runner(s, RCMSIM_MODEL_DIR, nullptr, delegateFactory(poison_at, &d));  // owns *d
    const RunMetrics m = runner.run(opt);
    EXPECT_FALSE(m.completed);
    EXPECT_EQ(m.end_reason, "abort");
    // the runner refuses the command before any plant sees it, naming the controller and t
    EXPECT_EQ(m.abort_reason, "controller delegate: non-finite command at t = 0.500 s");
    // the run stopped at the first poisoned step, and no NaN reached an output
    EXPECT_EQ(d->steps(), poison_at + 1);
    EXPECT_DOUBLE_EQ(m.sim_time_s, 0.5);
    const std::string csv = readFile((dir_ / mode / "timeseries.csv").string());
    EXPECT_FALSE(csv.empty());
    for (const char* bad : {"nan", "NaN", "inf"}) EXPECT_EQ(csv.find(bad), std::string::npos) << bad;
    const std::string json = metricsToJson(m);
    for (const char* bad : {"nan", "NaN", "inf"}) EXPECT_EQ(json.find(bad), std::string::npos) << bad;
    EXPECT_NE(json.find("\"completed\": false"), std::string::npos);
  }
}

}  // namespace
}  // namespace rcmsim::run
