// rcmsim-view: the window of `rcmsim view` (docs/viewer.md). `rcmsim view ...` starts it with
// the same arguments.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "glfw_window.hpp"
#include "rcmsim/app/arg_parser.hpp"
#include "rcmsim/app/commands.hpp"
#include "rcmsim/app/folder_run.hpp"
#include "rcmsim/app/interrupt.hpp"
#include "rcmsim/run/exit_code.hpp"
#include "view_source.hpp"
#include "viewer_app.hpp"

namespace {

using rcmsim::app::UsageError;

const char* kViewExit =
    "\nExit status: 0 the run completed (every `expect` passed) or the replay was closed; 1 bad\n"
    "command line or no display; 2 bad input (scenario, run folder, output folder): nothing\n"
    "written; 3 the run aborted, or the window was closed before its end (outputs marked\n"
    "closed); 4 an `expect` threshold failed; 130, 143 SIGINT, SIGTERM.\n"
    "Without a local display: ssh -X (X forwarding), or a virtual one: xvfb-run -s \"-screen 0\n"
    "1280x800x24\" rcmsim view ... (add --close-at-end so that it exits at the run's end).\n";

rcmsim::viewer::ViewOptions parseOptions(const rcmsim::app::Args& raw) {
  using rcmsim::app::parseDouble;
  const rcmsim::app::ParsedArgs a = rcmsim::app::parseCommandArgs("view", raw);
  if (a.positional.size() != 1) throw UsageError("view needs exactly one SCENARIO file or RUN_DIR (see --help)");
  rcmsim::viewer::ViewOptions o;
  o.target = a.positional[0];
  o.params = a.all("--param");
  o.out_dir = a.value("--out");
  o.model_dir = a.value("--model-dir");
  o.paused = a.has("--paused");
  o.close_at_end = a.has("--close-at-end");
  o.video_frame = a.has("--video-frame");
  o.plots = !a.has("--no-plots");
  if (const std::string sp = a.value("--speed"); !sp.empty()) {
    o.speed = sp == "max" ? HUGE_VAL : parseDouble(sp, "--speed");
    if (!(o.speed > 0.0)) throw UsageError("--speed " + sp + " must be > 0 (or max)");
  }
  if (const std::string t = a.value("--max-time"); !t.empty()) {
    o.max_time = parseDouble(t, "--max-time");
    if (!(*o.max_time > 0.0)) throw UsageError("--max-time " + t + " must be > 0 s");
  }
  if (const std::string t = a.value("--at"); !t.empty()) {
    o.at = parseDouble(t, "--at");
    if (*o.at < 0.0) throw UsageError("--at " + t + " must be >= 0 s");
  }
  if (const std::string sz = a.value("--size"); !sz.empty()) {
    int w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(sz.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 64 || h < 64 || w > 7680 || h > 4320) {
      throw UsageError("--size " + sz + ": expected WIDTHxHEIGHT in pixels, 64x64 to 7680x4320");
    }
    o.width = w;
    o.height = h;
  }
  const bool replay = std::filesystem::is_directory(o.target);
  if (replay && (!o.params.empty() || !o.out_dir.empty() || o.max_time)) {
    throw UsageError("view " + o.target + ": a replay takes no --param, --out or --max-time (they belong to a live run)");
  }
  if (!replay && o.at) throw UsageError("--at belongs to a replay (view RUN_DIR); a live run starts at t = 0");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  namespace app = rcmsim::app;
  namespace viewer = rcmsim::viewer;
  using rcmsim::run::ExitCode;
  using rcmsim::run::toInt;
  app::installInterruptHandlers();
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // one line per event, also into a pipe
  const app::Args raw(argv + 1, argv + argc);
  for (const std::string& s : raw) {
    if (s == "--help" || s == "-h") {
      std::printf("Usage:\n%s%s", app::commandHelpText("view").c_str(), kViewExit);
      return 0;
    }
  }
  viewer::ViewOptions o;
  try {
    o = parseOptions(raw);
  } catch (const UsageError& e) {
    app::printError(e.what());
    return toInt(ExitCode::kUsage);
  }
  // no display: said before anything is loaded or written
  try {
    viewer::GlfwWindow::requireDisplay();
  } catch (const viewer::NoDisplay& e) {
    app::printError(e.what());
    return toInt(ExitCode::kUsage);
  }
  std::unique_ptr<viewer::ViewSource> source;
  try {
    source = std::filesystem::is_directory(o.target) ? viewer::makeReplaySource(o) : viewer::makeLiveSource(o);
  } catch (const std::exception& e) {
    return app::failBeforeRun(e);
  }
  try {
    viewer::ViewerApp window(*source, o);
    return window.run();
  } catch (const app::FolderError& e) {
    // the run folder could not be prepared when the window opened: nothing was run
    app::printError(e.what());
    return toInt(ExitCode::kBadInput);
  } catch (const viewer::NoDisplay& e) {
    app::printError(e.what());
    source->close(false);
    return toInt(ExitCode::kUsage);
  } catch (const std::exception& e) {
    app::printError(std::string("view failed: ") + e.what());
    try {
      source->close(false);
    } catch (...) {
    }
    return toInt(ExitCode::kAborted);
  }
}
