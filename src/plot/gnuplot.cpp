#include "rcmsim/plot/gnuplot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

extern char** environ;

namespace rcmsim::plot {

std::string findGnuplot() {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const std::string candidate = dir + "/gnuplot";
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  throw PlotError("output.plots: gnuplot not found in PATH (install the Debian package gnuplot-nox, "
                  "or run with --no-plots)");
}

std::string dataBlock(const std::string& name, const std::vector<std::vector<double>>& columns) {
  std::string out = "$" + name + " << EOD\n";
  const std::size_t n = columns.empty() ? 0 : columns[0].size();
  char buf[32];
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const double v = columns[c][i];
      if (std::isfinite(v)) {
        std::snprintf(buf, sizeof buf, "%.9g", v);
      } else {
        std::snprintf(buf, sizeof buf, "NaN");
      }
      out += (c ? " " : "");
      out += buf;
    }
    out += "\n";
  }
  return out + "EOD\n";
}

std::string quoted(const std::string& text) {
  std::string r = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') r += '\\';
    r += (c == '\n') ? ' ' : c;
  }
  return r + "\"";
}

std::vector<std::size_t> thinKeepingPeaks(const std::vector<double>& y, std::size_t begin,
                                          std::size_t end, std::size_t max_points) {
  std::vector<std::size_t> kept;
  if (end <= begin || max_points == 0) return kept;
  const std::size_t n = end - begin;
  const std::size_t stride = std::max<std::size_t>(1, (n + max_points - 1) / max_points);
  for (std::size_t b = begin; b < end; b += stride) {
    std::size_t best = b;
    for (std::size_t i = b; i < std::min(end, b + stride); ++i) {
      if (y[i] > y[best] || (std::isnan(y[best]) && !std::isnan(y[i]))) best = i;
    }
    kept.push_back(best);
  }
  return kept;
}

namespace {

// runs gnuplot SCRIPT in dir with stderr into err_path; returns its exit status (-1: not run)
int runGnuplot(const std::string& gnuplot, const std::string& dir, const std::string& script,
               const std::string& err_path) {
  // the file actions run in order: open the log (its path may be relative to our own folder)
  // before changing into the figure's folder
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  std::vector<char*> argv = {const_cast<char*>(gnuplot.c_str()), const_cast<char*>(script.c_str()),
                             nullptr};
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, gnuplot.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

void drawFigure(const std::string& dir, const std::string& stem, const std::string& title_comment,
                const std::string& body_data, const std::string& body_plot, const FigureSize& size) {
  if (size.width < 300 || size.width > 4096 || size.height < 200 || size.height > 4096) {
    throw PlotError("figure size " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                    " must be in [300, 4096] x [200, 4096] px");
  }
  const std::string gnuplot = findGnuplot();
  namespace fs = std::filesystem;
  const fs::path base = fs::path(dir) / stem;
  const std::string script_name = stem + ".gp";
  {
    std::ofstream gp(base.string() + ".gp", std::ios::binary | std::ios::trunc);
    gp << "# " << title_comment << "\n"
       << "# Written by rcmsim; re-run with: gnuplot " << script_name
       << "  (writes " << stem << ".png and " << stem << ".svg)\n"
       << "set encoding utf8\n"
       << body_data
       << "do for [fmt in \"png svg\"] {\n"
       << "  if (fmt eq \"png\") {\n"
       << "    set terminal pngcairo size " << size.width << "," << size.height
       << " font \"DejaVu Sans,11\" enhanced linewidth 1.2\n"
       << "    set output " << quoted(stem + ".png") << "\n"
       << "  } else {\n"
       << "    set terminal svg size " << size.width << "," << size.height
       << " font \"DejaVu Sans,11\" enhanced linewidth 1.2 background \"white\"\n"
       << "    set output " << quoted(stem + ".svg") << "\n"
       << "  }\n"
       << body_plot << "\n"
       << "  unset output\n"
       << "}\n";
    if (!gp) throw PlotError(base.string() + ".gp: cannot write");
  }
  std::error_code ec;
  fs::remove(base.string() + ".png", ec);
  fs::remove(base.string() + ".svg", ec);
  const std::string err_path = base.string() + ".gp.log";
  const int status = runGnuplot(gnuplot, dir, script_name, err_path);
  std::ifstream err(err_path);
  std::string first, line;
  while (std::getline(err, line)) {
    // gnuplot's warnings (e.g. points skipped on a log axis) are not failures
    if (line.find("warning") != std::string::npos || line.empty()) continue;
    if (first.empty()) first = line;
  }
  const bool written = fs::is_regular_file(base.string() + ".png") && fs::file_size(base.string() + ".png", ec) > 0 &&
                       fs::is_regular_file(base.string() + ".svg");
  if (status != 0 || !written) {
    throw PlotError(base.string() + ".gp: gnuplot " +
                    (status < 0 ? std::string("could not be run") : "exited " + std::to_string(status)) +
                    (first.empty() ? "" : ": " + first) + " (see " + err_path + ")");
  }
  fs::remove(err_path, ec);
}

}  // namespace rcmsim::plot
