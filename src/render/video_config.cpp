#include "rcmsim/render/video_config.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "rcmsim/render/render_error.hpp"

namespace rcmsim::render {

namespace {

void checkSize(const char* field, int value) {
  std::ostringstream msg;
  if (value < 16 || value > 4096) {
    msg << "video." << field << ": " << value << " must be in [16, 4096] px";
    throw RenderError(msg.str());
  }
  if (value % 2 != 0) {
    msg << "video." << field << ": " << value << " must be even (H.264 yuv420p)";
    throw RenderError(msg.str());
  }
}

bool isExecutableFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

}  // namespace

void VideoConfig::validate() const {
  std::ostringstream msg;
  checkSize("width", width);
  checkSize("height", height);
  if (!(fps > 0.0 && fps <= 240.0)) {
    msg << "video.fps: " << fps << " must be in (0, 240] frames/s";
    throw RenderError(msg.str());
  }
  camera.validate("video.camera");
  if (side_by_side) closeup_camera.validate("video.closeup_camera");
  if (!(trace_min_spacing_m >= 0.0) || !std::isfinite(trace_min_spacing_m)) {
    msg << "video.trace_min_spacing_m: " << trace_min_spacing_m << " must be >= 0 m";
    throw RenderError(msg.str());
  }
  if (crf < 0 || crf > 51) {
    msg << "video.crf: " << crf << " must be in [0, 51]";
    throw RenderError(msg.str());
  }
  static const char* const kPresets[] = {"ultrafast", "superfast", "veryfast", "faster",  "fast",
                                         "medium",    "slow",      "slower",   "veryslow"};
  bool known = false;
  for (const char* p : kPresets) known = known || preset == p;
  if (!known) {
    throw RenderError("Unknown video.preset: '" + preset +
                      "' (expected ultrafast, superfast, veryfast, faster, fast, medium, slow, "
                      "slower, veryslow)");
  }
  if (multisamples < -1 || multisamples > 16) {
    msg << "video.multisamples: " << multisamples << " must be -1 (model) or in [0, 16]";
    throw RenderError(msg.str());
  }
  if (ring_frames < 2 || ring_frames > 64) {
    msg << "video.ring_frames: " << ring_frames << " must be in [2, 64]";
    throw RenderError(msg.str());
  }
}

std::string findExecutable(const std::string& program) {
  if (program.empty()) throw RenderError("empty program name");
  if (program.find('/') != std::string::npos) {
    if (isExecutableFile(program)) return program;
    throw RenderError(program + " not found or not executable");
  }
  const char* path_env = std::getenv("PATH");
  std::string path = path_env ? path_env : "";
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find(':', start), path.size());
    const std::string dir = end > start ? path.substr(start, end - start) : ".";
    const std::string candidate = dir + "/" + program;
    if (isExecutableFile(candidate)) return candidate;
    start = end + 1;
  }
  throw RenderError(program + " not found in PATH (install ffmpeg for --video)");
}

void checkOutputDirectoryWritable(const std::string& dir) {
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) {
    throw RenderError("output folder '" + dir + "' does not exist: " + std::strerror(errno));
  }
  if (!S_ISDIR(st.st_mode)) throw RenderError("output folder '" + dir + "' is not a directory");
  // create and remove a probe file: access() says yes to root even on read-only mounts
  std::string probe = dir + "/.rcmsim_write_probe_XXXXXX";
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) {
    throw RenderError("output folder '" + dir + "' is not writable: " + std::strerror(errno));
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

void checkVideoPreflight(const mjModel* m, const VideoConfig& config,
                         const std::string& output_dir) {
  config.validate();
  config.camera.validateAgainst(m, "video.camera");
  if (config.side_by_side) config.closeup_camera.validateAgainst(m, "video.closeup_camera");
  findExecutable("ffmpeg");
  checkOutputDirectoryWritable(output_dir);
}

}  // namespace rcmsim::render
