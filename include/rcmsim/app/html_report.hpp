// report.html: one self-contained page per run folder, and one per sweep folder.
#pragma once

#include <string>

#include "rcmsim/run/run_metrics.hpp"
#include "rcmsim/scenario/scenario.hpp"

namespace rcmsim::app {

/// Writes DIR/report.html for a run: the metrics table, the figures found in DIR (errors.svg,
/// path.svg, force.svg, inlined), the video (DIR/video.mp4, referenced) when there is one, and
/// the scenario as loaded (scenario::toYaml, every default included). The page loads nothing
/// from a network: no scripts, no fonts, no stylesheets outside it. Throws std::runtime_error
/// when the file cannot be written.
void writeRunReport(const std::string& dir, const scenario::Scenario& s, const run::RunMetrics& m);

/// Writes DIR/report.html for a sweep: DIR/sweep.csv as a table (each point's values, status,
/// reason and main metrics, failed points marked) and the heatmaps found in DIR
/// (heatmap_*.svg, inlined). Throws std::runtime_error when a file cannot be read or written.
void writeSweepReport(const std::string& dir, const std::string& csv_name = "sweep.csv");

}  // namespace rcmsim::app
