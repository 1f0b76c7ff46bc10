#include "rcmsim/app/sweep_runner.hpp"

#include "rcmsim/app/csv_record.hpp"
#include "rcmsim/app/regression_suite.hpp"
#include "rcmsim/io/input_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <charconv>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "rcmsim/run/atomic_file.hpp"
#include "rcmsim/run/exit_code.hpp"
#include "rcmsim/run/model_paths.hpp"
#include "rcmsim/run/metric_columns.hpp"
#include "rcmsim/run/run_outcome.hpp"
#include "rcmsim/run/runner.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"
#include "rcmsim/sim/world_loader.hpp"

namespace rcmsim::app {
namespace {

// the insertion's statistics of a point, from the shared metric table (run::metricColumns)
constexpr std::size_t kStatColumns = 13;  // rcm (4), path (4), trocar (3), trocar rcm, estimate
const char* kRunColumns =
    "status,reason,completed,end_reason,reached_insertion,sim_time_s,control_steps,"
    "approach_duration_s,path_progress";

std::string metricHeader() {
  std::string h = kRunColumns;
  for (std::size_t i = 0; i < kStatColumns; ++i) h += std::string(",") + run::metricColumns()[i].name;
  return h;
}

std::string num(double x) { return std::isfinite(x) ? formatDouble(x) : std::string(); }

// world models shared between points whose world is the same (same generated MJCF text)
class ModelCache {
 public:
  explicit ModelCache(std::string template_path)
      : template_path_(std::move(template_path)), template_text_(sim::readTextFile(template_path_)) {}
  sim::MjModelShared get(const scenario::Scenario& s, const run::RobotSetup& robot) {
    const std::string xml = sim::generateWorldXml(template_text_, template_path_, run::worldConfigFor(s, robot));
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = cache_.find(xml);
    if (it != cache_.end()) return it->second;
    // the runner's loader: the joint-range check of the start, and the mesh fallback
    sim::MjModelShared m(run::loadScenarioWorld(template_path_, s, robot));
    if (cache_.size() > 64) cache_.clear();  // bound the memory of very wide world sweeps
    cache_.emplace(xml, m);
    return m;
  }

 private:
  std::string template_path_;
  std::string template_text_;
  std::mutex mutex_;
  std::map<std::string, sim::MjModelShared> cache_;
};

struct PointRow {
  long long point{-1};
  std::string text;  // the CSV row, without newline
};

std::string runPoint(const SweepGrid& grid, long long point, const SweepOptions& opt,
                     const std::string& model_dir, ModelCache& models, int& status_out,
                     std::string& reason_out) {
  const std::vector<std::string> values = grid.pointValues(point);
  std::string row = std::to_string(point);
  for (const auto& v : values) row += "," + csvField(v);

  int status = 0;
  std::string reason;
  run::RunMetrics m;
  bool ran = false;
  try {
    std::vector<scenario::ParamOverride> overrides;
    for (const auto& f : opt.fixed) overrides.push_back(scenario::parseParamOverride(f));
    for (std::size_t a = 0; a < values.size(); ++a) overrides.push_back({grid.axes()[a].key, values[a]});
    const scenario::Scenario s = scenario::loadScenario(opt.scenario_path, overrides);
    auto robot = std::make_shared<const run::RobotSetup>(run::setupRobot(s, model_dir));
    sim::MjModelShared world;
    if (s.mode == scenario::Mode::kDynamic) world = models.get(s, *robot);
    run::Runner runner(s, model_dir, world, {}, robot);
    run::RunOptions ro;
    ro.stop = opt.stop;
    m = runner.run(ro);
    ran = true;
    const run::RunOutcome o = run::outcomeOf(m);
    status = run::toInt(o.code);
    reason = o.summary();
  } catch (const std::exception& e) {
    status = run::toInt(run::ExitCode::kBadInput);
    reason = e.what();
  }
  row += "," + std::to_string(status) + "," + csvField(reason);
  status_out = status;
  reason_out = reason;
  if (!ran) {
    row += std::string(7 + kStatColumns, ',');  // the metric columns after the reason stay empty
    return row;
  }
  row += std::string(",") + (m.completed ? "true" : "false") + "," + m.end_reason;
  row += std::string(",") + (m.reached_insertion ? "true" : "false");
  row += "," + num(m.sim_time_s) + "," + std::to_string(m.control_steps);
  // an approach that never ended has no duration: empty, not a false 0 (as in compare.csv and
  // metrics.json's null)
  row += "," + (m.reached_insertion ? num(m.approach_duration_s) : std::string()) + "," +
         num(m.path_progress);
  // never measured (no insertion, no trocar): empty, not 0
  for (std::size_t i = 0; i < kStatColumns; ++i) row += "," + num(run::metricColumns()[i].value(m));
  return row;
}

std::string commentLine(const SweepGrid& grid) {
  return "# rcmsim sweep grid_points=" + std::to_string(grid.size());
}

// what makes a sweep this sweep, as the comment lines after line 1 (docs/sweeps.md): the base
// scenario's content, each axis with its values, the --set pairs. Resume and merge compare them.
std::vector<std::string> identityLines(const SweepGrid& grid, const SweepOptions& opt) {
  std::vector<std::string> lines;
  lines.push_back("# scenario_fnv1a64: " + scenarioFileHash(opt.scenario_path));
  for (const SweepAxis& a : grid.axes()) {
    std::string values;
    for (const std::string& v : a.values) values += (values.empty() ? "" : ",") + v;
    lines.push_back("# axis " + a.key + ": " + values);
  }
  std::string set;
  for (const std::string& kv : opt.fixed) set += (set.empty() ? "" : "; ") + kv;
  lines.push_back("# set: " + (set.empty() ? std::string("(none)") : set));
  return lines;
}

// line 1, the identity lines and the header: the first lines of sweep.csv and its partial file
std::string csvHead(const SweepGrid& grid, const SweepOptions& opt) {
  std::string head = commentLine(grid) + "\n";
  for (const std::string& l : identityLines(grid, opt)) head += l + "\n";
  return head + sweepCsvHeader(grid) + "\n";
}

// the lines of `text` before its first row: the comment lines and the header
std::vector<std::string> headLines(std::istream& in) {
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    lines.push_back(line);
    if (line.empty() || line[0] != '#') break;  // the header ends the head
  }
  return lines;
}

// the first line where two heads differ, in words ("its '# axis a: 1,2' is '# axis a: 1,3'")
std::string headDifference(const std::vector<std::string>& theirs, const std::vector<std::string>& ours) {
  for (std::size_t i = 0; i < std::max(theirs.size(), ours.size()); ++i) {
    const std::string a = i < theirs.size() ? theirs[i] : "(nothing)";
    const std::string b = i < ours.size() ? ours[i] : "(nothing)";
    if (a != b) return "line " + std::to_string(i + 1) + " is '" + a + "', not '" + b + "'";
  }
  return "";
}

// the fields of one CSV row (empty when a quote is left open: a row cut mid-write)
std::vector<std::string> splitCsvRow(const std::string& line) {
  std::vector<std::string> fields;
  if (!splitCsvRecord(line, fields)) fields.clear();
  return fields;
}

// the rows of an interrupted sweep's sweep.partial.csv, by point; throws when the file is missing
// or was written for another grid
std::map<long long, std::string> readPartialRows(const std::string& path, const SweepGrid& grid,
                                                 const SweepOptions& opt) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw std::runtime_error(path + ": nothing to resume (no sweep.partial.csv: the sweep in this folder finished, or never started)");
  }
  std::istringstream in(io::readInputFile(path, io::kMaxSweepCsvBytes));
  const std::vector<std::string> theirs = headLines(in);
  std::istringstream ours_text(csvHead(grid, opt));
  const std::vector<std::string> ours = headLines(ours_text);
  if (theirs != ours) {
    throw std::runtime_error(path + ": written by another sweep (" + headDifference(theirs, ours) +
                             "); --resume needs the same scenario file, --param axes and --set");
  }
  const std::string header = ours.back();
  std::string line;
  std::map<long long, std::string> rows;
  const std::size_t fields = splitCsvRow(header).size();
  while (std::getline(in, line)) {
    // a row cut by the interrupt mid-write is not kept
    if (line.empty() || splitCsvRow(line).size() != fields) continue;
    const std::string first = line.substr(0, line.find(','));
    long long point = -1;
    const auto r = std::from_chars(first.data(), first.data() + first.size(), point);
    if (r.ec != std::errc() || r.ptr != first.data() + first.size()) continue;  // not a row
    if (point >= 0 && point < grid.size()) rows[point] = line;
  }
  return rows;
}

}  // namespace

std::string sweepCsvHeader(const SweepGrid& grid) {
  std::string h = "point";
  for (const auto& a : grid.axes()) h += "," + csvField(a.key);
  return h + "," + metricHeader();
}

SweepSummary runSweep(const SweepGrid& grid, const SweepOptions& opt) {
  const std::string model_dir = opt.model_dir.empty() ? run::findModelDir() : opt.model_dir;
  ModelCache models(model_dir + "/world.xml.in");
  const std::vector<long long> points = shardPoints(grid.size(), opt.shard_index, opt.shard_count);
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = std::max(1, std::min<int>(opt.jobs > 0 ? opt.jobs : hw, static_cast<int>(std::max<std::size_t>(1, points.size()))));

  SweepSummary summary;
  summary.csv_path = opt.out_dir + "/" + opt.csv_name;
  const std::string partial_path = opt.out_dir + "/sweep.partial.csv";
  // --resume: the rows an interrupted sweep of the same grid finished are kept as they are
  std::map<long long, std::string> finished;
  if (opt.resume) finished = readPartialRows(partial_path, grid, opt);
  std::FILE* partial = std::fopen(partial_path.c_str(), "w");
  if (!partial) throw std::runtime_error(partial_path + ": cannot open for writing");
  std::fputs(csvHead(grid, opt).c_str(), partial);

  std::vector<std::string> rows(points.size());
  std::vector<std::string> failures(points.size());  // empty: the point passed
  std::vector<std::size_t> todo;  // slots still to run
  for (std::size_t slot = 0; slot < points.size(); ++slot) {
    const auto it = finished.find(points[slot]);
    if (it == finished.end()) {
      todo.push_back(slot);
      continue;
    }
    rows[slot] = it->second;
    std::fprintf(partial, "%s\n", it->second.c_str());
    const std::vector<std::string> f = splitCsvRow(it->second);
    const std::size_t status_field = 1 + grid.axes().size();
    if (f.size() > status_field + 1 && f[status_field] != "0") {
      failures[slot] = "point " + std::to_string(points[slot]) + ": " + f[status_field + 1];
    }
    ++summary.resumed;
  }
  std::fflush(partial);
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  long long done = 0, failed = 0;
  const auto start = std::chrono::steady_clock::now();
  const bool tty = opt.progress && isatty(STDERR_FILENO);

  auto worker = [&]() {
    for (;;) {
      if (opt.stop != nullptr && opt.stop->load(std::memory_order_relaxed) != 0) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= todo.size()) return;
      const std::size_t slot = todo[i];
      int status = 0;
      std::string reason;
      std::string row = runPoint(grid, points[slot], opt, model_dir, models, status, reason);
      // a point cut short by the interrupt is not a result: --resume runs it again
      if (opt.stop != nullptr && opt.stop->load(std::memory_order_relaxed) != 0) return;
      std::lock_guard<std::mutex> lock(mutex);
      rows[slot] = row;
      if (status != 0) failures[slot] = "point " + std::to_string(points[slot]) + ": " + reason;
      std::fprintf(partial, "%s\n", row.c_str());
      std::fflush(partial);
      ++done;
      if (opt.progress) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double eta = done > 0 ? el / static_cast<double>(done) * static_cast<double>(todo.size() - done) : 0.0;
        std::fprintf(stderr, "%ssweep: %lld/%zu points done, %.1f s elapsed, ETA %.1f s%s", tty ? "\r" : "",
                     done + summary.resumed, points.size(), el, eta, tty ? "" : "\n");
        std::fflush(stderr);
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (opt.progress && tty) std::fprintf(stderr, "\n");
  std::fclose(partial);
  summary.points = static_cast<long long>(points.size());
  if (opt.stop != nullptr && opt.stop->load(std::memory_order_relaxed) != 0) {
    // the finished rows stay in sweep.partial.csv; no sweep.csv is presented as complete
    summary.interrupted = true;
    summary.finished = done + summary.resumed;
    summary.csv_path = partial_path;
    summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return summary;
  }
  summary.finished = done + summary.resumed;

  // the status is the first field after the values
  const std::size_t status_field = 1 + grid.axes().size();
  for (const auto& r : rows) {
    std::size_t pos = 0;
    for (std::size_t f = 0; f < status_field; ++f) pos = r.find(',', pos) + 1;
    if (r.compare(pos, 2, "0,") != 0) ++failed;
  }

  std::string out = csvHead(grid, opt);
  for (const auto& r : rows) out += r + "\n";
  run::writeFileAtomically(summary.csv_path, out);
  std::remove(partial_path.c_str());
  summary.points = static_cast<long long>(points.size());
  summary.failed = failed;
  for (const auto& f : failures) {
    if (!f.empty()) {
      summary.first_failure = f;
      break;
    }
  }
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

void mergeSweepCsvs(const std::vector<std::string>& inputs, const std::string& output) {
  if (inputs.empty()) throw std::runtime_error("sweep-merge: no input CSV files");
  std::vector<std::string> first_head;
  std::map<long long, std::string> rows;
  for (const auto& given : inputs) {
    // a shard's output folder stands for its sweep.csv
    std::string path = given;
    std::error_code ec;
    if (std::filesystem::is_directory(given, ec)) {
      path = (std::filesystem::path(given) / "sweep.csv").string();
      if (!std::filesystem::exists(path, ec)) {
        throw std::runtime_error(given + ": a folder without sweep.csv (give a shard's --out folder or its sweep.csv)");
      }
    }
    std::istringstream in(io::readInputFile(path, io::kMaxSweepCsvBytes));
    std::string line;
    const std::vector<std::string> head = headLines(in);
    if (head.empty() || head[0].rfind("# rcmsim sweep grid_points=", 0) != 0) {
      throw std::runtime_error(path + ": line 1: not an rcmsim sweep CSV (expected '# rcmsim sweep grid_points=N')");
    }
    if (head.size() < 2 || head.back().empty() || head.back()[0] == '#') {
      throw std::runtime_error(path + ": missing header");
    }
    // shards of one sweep: the same scenario, axes, --set and columns
    if (first_head.empty()) {
      first_head = head;
    } else if (head != first_head) {
      throw std::runtime_error(path + ": not a shard of the sweep of " + inputs.front() + " (" +
                               headDifference(head, first_head) + ")");
    }
    int line_no = static_cast<int>(head.size());
    while (std::getline(in, line)) {
      ++line_no;
      if (line.empty()) continue;
      char* end = nullptr;
      const long long p = std::strtoll(line.c_str(), &end, 10);
      if (end == line.c_str() || *end != ',') {
        throw std::runtime_error(path + ": line " + std::to_string(line_no) + ": no point index");
      }
      if (!rows.emplace(p, line).second) {
        throw std::runtime_error(path + ": line " + std::to_string(line_no) + ": point " + std::to_string(p) + " appears twice");
      }
    }
  }
  const long long n = std::strtoll(first_head[0].c_str() + std::string("# rcmsim sweep grid_points=").size(), nullptr, 10);
  for (long long i = 0; i < n; ++i) {
    if (!rows.count(i)) throw std::runtime_error("sweep-merge: point " + std::to_string(i) + " of " + std::to_string(n) + " is missing (a shard not given or not finished?)");
  }
  if (static_cast<long long>(rows.size()) != n) throw std::runtime_error("sweep-merge: points outside the grid");
  std::string out;
  for (const std::string& l : first_head) out += l + "\n";
  for (const auto& [p, r] : rows) out += r + "\n";
  run::writeFileAtomically(output, out);
}

}  // namespace rcmsim::app
