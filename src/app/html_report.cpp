#include "rcmsim/app/html_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "rcmsim/app/csv_record.hpp"
#include "rcmsim/run/atomic_file.hpp"
#include "rcmsim/scenario/scenario_yaml.hpp"

namespace fs = std::filesystem;

namespace rcmsim::app {
namespace {

std::string escape(const std::string& s) {
  std::string r;
  r.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      default: r += c;
    }
  }
  return r;
}

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// an SVG file's <svg> element, without its XML prolog, to inline into the page
std::string inlineSvg(const fs::path& p) {
  const std::string text = readText(p);
  const std::size_t at = text.find("<svg");
  return at == std::string::npos ? std::string() : text.substr(at);
}

const char* kStyle =
    "<style>\n"
    "body{font-family:'DejaVu Sans',sans-serif;margin:24px;color:#222;max-width:1500px}\n"
    "h1{font-size:22px}h2{font-size:18px;margin-top:28px;border-bottom:1px solid #ccc}\n"
    "table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ccc;padding:3px 8px;"
    "text-align:right}th{background:#f0f0f0}td.k{text-align:left}\n"
    "tr.failed td{background:#fde2e2}.ok{color:#137333;font-weight:bold}"
    ".bad{color:#b3261e;font-weight:bold}\n"
    "figure{margin:12px 0}figure svg{max-width:100%;height:auto;border:1px solid #eee}\n"
    "pre{background:#f7f7f7;padding:10px;font-size:12px;overflow:auto;max-height:600px}\n"
    "</style>\n";

std::string sig(double v, const char* unit, double scale = 1.0) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, unit[0] ? "%.4g %s" : "%.4g", v * scale, unit);
  return buf;
}

}  // namespace

void writeRunReport(const std::string& dir, const scenario::Scenario& s, const run::RunMetrics& m) {
  std::ostringstream h;
  const bool ins = m.reached_insertion;
  const double nan = std::nan("");
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
    << "<title>rcmsim run: " << escape(m.scenario) << "</title>\n" << kStyle << "</head><body>\n"
    << "<h1>rcmsim run: " << escape(m.scenario) << " (" << escape(m.mode) << ", " << escape(m.controller)
    << ")</h1>\n<p>";
  if (m.completed) {
    h << "<span class=\"ok\">completed</span> (" << escape(m.end_reason) << ")";
  } else {
    h << "<span class=\"bad\">incomplete</span>: " << escape(m.abort_reason);
  }
  if (m.expect_checked) {
    h << "; expect: "
      << (m.expect_failures.empty() ? "<span class=\"ok\">all thresholds passed</span>"
                                    : "<span class=\"bad\">" + std::to_string(m.expect_failures.size()) +
                                          " failed</span>");
  }
  h << ". Source: " << escape(s.source) << ".</p>\n";
  if (!m.expect_failures.empty()) {
    h << "<ul>\n";
    for (const auto& f : m.expect_failures) h << "<li>expect." << escape(f) << "</li>\n";
    h << "</ul>\n";
  }
  h << "<h2>Metrics</h2>\n<table>\n<tr><th>quantity</th><th>value</th></tr>\n";
  auto row = [&](const std::string& k, const std::string& v) {
    h << "<tr><td class=\"k\">" << escape(k) << "</td><td>" << escape(v) << "</td></tr>\n";
  };
  row("simulated time", sig(m.sim_time_s, "s"));
  row("real-time factor", sig(m.realtimeFactor(), "x"));
  row("approach duration", sig(ins ? m.approach_duration_s : nan, "s"));
  row("insertion duration", sig(ins ? m.insertion_duration_s : nan, "s"));
  row("path progress", sig(m.path_progress, ""));
  row("RCM error max / RMS", sig(ins ? m.rcm_error_m.max() : nan, "µm", 1e6) + " / " +
                                 sig(ins ? m.rcm_error_m.rms() : nan, "µm", 1e6));
  row("path error RMS / max", sig(ins ? m.path_error_m.rms() : nan, "µm", 1e6) + " / " +
                                  sig(ins ? m.path_error_m.max() : nan, "µm", 1e6));
  if (m.has_trocar) {
    row("trocar force max / RMS", sig(ins ? m.trocar_force_n.max() : nan, "N") + " / " +
                                      sig(ins ? m.trocar_force_n.rms() : nan, "N"));
    row("RCM error to the trocar centre, max", sig(ins ? m.rcm_error_trocar_m.max() : nan, "µm", 1e6));
  }
  row("RCM drift slope", sig(ins ? m.rcm_drift.slope : nan, "µm/s", 1e6));
  row("command (" + m.limits_mode + ")", std::string(m.admissible() ? "admissible" : "NOT admissible") +
                                             "; of the limits: velocity " + sig(m.max_velocity_ratio, "") +
                                             ", acceleration " + sig(m.max_acceleration_ratio, "") +
                                             ", jerk " + sig(m.max_jerk_ratio, ""));
  row("safety-net steps", std::to_string(m.limited_steps));
  row("control steps", std::to_string(m.control_steps));
  h << "</table>\n<h2>Figures</h2>\n";
  int figures = 0;
  for (const char* name : {"errors", "path", "force", "clearance"}) {
    const fs::path svg = fs::path(dir) / (std::string(name) + ".svg");
    if (!fs::is_regular_file(svg)) continue;
    h << "<figure id=\"fig-" << name << "\">" << inlineSvg(svg) << "<figcaption>" << name
      << ".svg (also " << name << ".png and the gnuplot script " << name << ".gp)</figcaption></figure>\n";
    ++figures;
  }
  if (figures == 0) h << "<p>No figures (run with plots off, or it ended after one step).</p>\n";
  if (fs::is_regular_file(fs::path(dir) / "video.mp4")) {
    h << "<h2>Video</h2>\n<video src=\"video.mp4\" controls width=\"" << s.output.width << "\"></video>\n";
  }
  h << "<h2>Scenario as loaded (every default included)</h2>\n<pre>" << escape(scenario::toYaml(s))
    << "</pre>\n<p>Files in this folder: metrics.json, timeseries.csv, scenario.yaml (the same "
       "text as above; it loads as a scenario).</p>\n</body></html>\n";
  run::writeFileAtomically((fs::path(dir) / "report.html").string(), h.str());
}

void writeSweepReport(const std::string& dir, const std::string& csv_name) {
  const fs::path csv = fs::path(dir) / csv_name;
  std::ifstream in(csv, std::ios::binary);
  if (!in) throw std::runtime_error(csv.string() + ": cannot read");
  std::string line, comment;
  std::vector<std::string> header, fields;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') {
      comment = line.substr(1);
      continue;
    }
    if (header.empty()) {
      splitCsvRecord(line, header);
      continue;
    }
    if (line.empty()) continue;
    splitCsvRecord(line, fields);
    rows.push_back(fields);
  }
  const auto col = [&](const std::string& name) -> int {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int status = col("status");
  if (status < 0) throw std::runtime_error(csv.string() + ": no status column (not a sweep CSV)");
  // the axes sit between "point" and "status"; then the metrics worth a glance
  std::vector<int> shown;
  for (int i = 0; i <= status + 1 && i < static_cast<int>(header.size()); ++i) shown.push_back(i);
  for (const char* m : {"path_progress", "rcm_error_max_m", "rcm_error_rms_m", "path_error_rms_m",
                        "path_error_std_m", "trocar_force_max_n"}) {
    if (col(m) >= 0) shown.push_back(col(m));
  }
  std::size_t failed = 0;
  for (const auto& r : rows) failed += (status < static_cast<int>(r.size()) && r[status] != "0");
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>rcmsim sweep</title>\n"
    << kStyle << "</head><body>\n<h1>rcmsim sweep</h1>\n<p>" << escape(comment) << "</p>\n<p>"
    << rows.size() << " points, " << (failed ? "<span class=\"bad\">" : "<span class=\"ok\">") << failed
    << " failed</span>. Lengths in m, forces in N (the columns' units).</p>\n";
  h << "<h2>Heatmaps</h2>\n";
  int maps = 0;
  std::vector<fs::path> svgs;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("heatmap_", 0) == 0 && e.path().extension() == ".svg") svgs.push_back(e.path());
  }
  std::sort(svgs.begin(), svgs.end());
  for (const auto& p : svgs) {
    h << "<figure>" << inlineSvg(p) << "<figcaption>" << escape(p.filename().string()) << "</figcaption></figure>\n";
    ++maps;
  }
  if (maps == 0) h << "<p>No heatmaps (a sweep over other than 2 axes, a shard, or --no-plots).</p>\n";
  h << "<h2>Grid</h2>\n<table>\n<tr>";
  for (int i : shown) h << "<th>" << escape(header[i]) << "</th>";
  h << "</tr>\n";
  for (const auto& r : rows) {
    const bool bad = status < static_cast<int>(r.size()) && r[status] != "0";
    h << (bad ? "<tr class=\"failed\">" : "<tr>");
    for (int i : shown) h << "<td>" << (i < static_cast<int>(r.size()) ? escape(r[i]) : "") << "</td>";
    h << "</tr>\n";
  }
  h << "</table>\n</body></html>\n";
  run::writeFileAtomically((fs::path(dir) / "report.html").string(), h.str());
}

}  // namespace rcmsim::app
