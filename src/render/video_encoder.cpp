#include "rcmsim/render/video_encoder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "rcmsim/render/render_error.hpp"
#include "rcmsim/render/video_config.hpp"

extern char** environ;

namespace rcmsim::render {

namespace {

// writes all of buf; false on any error (EPIPE when ffmpeg has gone)
bool writeAll(int fd, const unsigned char* buf, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, buf, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    buf += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

}  // namespace

struct VideoEncoder::Impl {
  EncoderSettings settings;
  std::string output_path;
  std::size_t frame_bytes{0};
  std::vector<std::vector<unsigned char>> slots;
  std::vector<int> repeat;
  int write_idx{0};  // next slot the producer fills
  int read_idx{0};   // next slot the writer sends
  int filled{0};     // committed slots not yet written
  bool acquired{false};
  bool closing{false};
  bool failed{false};
  bool finished{false};
  std::mutex mu;
  std::condition_variable not_full;
  std::condition_variable not_empty;
  std::thread writer;
  int fd{-1};
  pid_t pid{-1};
  std::atomic<long> frames_written{0};
  double blocked_s{0.0};

  void writerLoop() {
    // a dead ffmpeg must give EPIPE here, not kill the simulator with SIGPIPE
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    for (;;) {
      int idx = 0;
      {
        std::unique_lock<std::mutex> lock(mu);
        not_empty.wait(lock, [&] { return filled > 0 || closing; });
        if (filled == 0) break;
        idx = read_idx;
      }
      bool ok = !failed;
      for (int r = 0; ok && r < repeat[idx]; ++r) {
        ok = writeAll(fd, slots[idx].data(), frame_bytes);
        if (ok) ++frames_written;
      }
      {
        std::lock_guard<std::mutex> lock(mu);
        if (!ok) failed = true;
        read_idx = (read_idx + 1) % static_cast<int>(slots.size());
        --filled;
      }
      not_full.notify_one();
    }
    // drain any SIGPIPE raised while it was blocked, so it does not fire later
    if (failed) {
      struct timespec zero {};
      while (sigtimedwait(&set, nullptr, &zero) > 0) {
      }
    }
  }
};

VideoEncoder::VideoEncoder(const std::string& output_path, const EncoderSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.settings = settings;
  s.output_path = output_path;
  std::ostringstream msg;
  if (settings.width <= 0 || settings.height <= 0 || settings.width % 2 || settings.height % 2) {
    msg << "encoder size: " << settings.width << "x" << settings.height
        << " must be positive and even px";
    throw RenderError(msg.str());
  }
  if (!(settings.fps > 0.0)) {
    msg << "encoder fps: " << settings.fps << " must be > 0 frames/s";
    throw RenderError(msg.str());
  }
  if (settings.ring_frames < 2) {
    msg << "encoder ring_frames: " << settings.ring_frames << " must be >= 2";
    throw RenderError(msg.str());
  }
  const std::string ffmpeg = findExecutable(settings.ffmpeg);

  // preallocate the ring
  s.frame_bytes = static_cast<std::size_t>(settings.width) * settings.height * 3;
  s.slots.assign(static_cast<std::size_t>(settings.ring_frames),
                 std::vector<unsigned char>(s.frame_bytes, 0));
  s.repeat.assign(static_cast<std::size_t>(settings.ring_frames), 1);

  // ffmpeg reads raw rgb24 (bottom row first) from stdin
  char size[32];
  char rate[32];
  char crf[16];
  std::snprintf(size, sizeof(size), "%dx%d", settings.width, settings.height);
  std::snprintf(rate, sizeof(rate), "%.9g", settings.fps);
  std::snprintf(crf, sizeof(crf), "%d", settings.crf);
  std::vector<std::string> args = {
      ffmpeg,     "-hide_banner", "-loglevel",     "error", "-y",       "-f",
      "rawvideo", "-pix_fmt",     "rgb24",         "-s",    size,       "-framerate",
      rate,       "-i",           "pipe:0",        "-vf",   "vflip",    "-c:v",
      "libx264",  "-preset",      settings.preset, "-crf",  crf,        "-pix_fmt",
      "yuv420p",  "-movflags",    "+faststart",    "-an",   output_path};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw RenderError(std::string("pipe for ffmpeg failed: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // own process group (Ctrl-C reaches only the simulator), default signals, empty mask
  sigset_t empty;
  sigemptyset(&empty);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setsigmask(&attr, &empty);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr,
                           POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  const int rc = posix_spawn(&s.pid, ffmpeg.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    throw RenderError("cannot start " + ffmpeg + ": " + std::strerror(rc));
  }
  s.fd = fds[1];
  s.writer = std::thread([this] { impl_->writerLoop(); });
}

VideoEncoder::~VideoEncoder() {
  try {
    finish();
  } catch (...) {
    // destructors must not throw; finish() reports errors to callers who ask
  }
}

unsigned char* VideoEncoder::acquireFrame() {
  Impl& s = *impl_;
  std::unique_lock<std::mutex> lock(s.mu);
  if (s.closing) throw RenderError(s.output_path + ": encoder already finished");
  const int n = static_cast<int>(s.slots.size());
  if (s.filled >= n && !s.failed) {
    const auto t0 = std::chrono::steady_clock::now();
    s.not_full.wait(lock, [&] { return s.filled < n || s.failed; });
    s.blocked_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (s.failed) throw RenderError(s.output_path + ": ffmpeg stopped reading frames");
  s.acquired = true;
  return s.slots[static_cast<std::size_t>(s.write_idx)].data();
}

void VideoEncoder::commitFrame(int repeat) {
  Impl& s = *impl_;
  {
    std::lock_guard<std::mutex> lock(s.mu);
    if (!s.acquired) throw RenderError(s.output_path + ": commitFrame() without acquireFrame()");
    s.acquired = false;
    s.repeat[static_cast<std::size_t>(s.write_idx)] = repeat < 1 ? 1 : repeat;
    s.write_idx = (s.write_idx + 1) % static_cast<int>(s.slots.size());
    ++s.filled;
  }
  s.not_empty.notify_one();
}

void VideoEncoder::finish() {
  Impl& s = *impl_;
  if (s.finished) return;
  s.finished = true;
  {
    std::lock_guard<std::mutex> lock(s.mu);
    s.closing = true;
  }
  s.not_empty.notify_one();
  if (s.writer.joinable()) s.writer.join();
  if (s.fd >= 0) ::close(s.fd);
  s.fd = -1;
  // wait for ffmpeg to write the trailer
  int status = 0;
  pid_t r = -1;
  do {
    r = ::waitpid(s.pid, &status, 0);
  } while (r < 0 && errno == EINTR);
  if (r < 0) throw RenderError(s.output_path + ": waitpid for ffmpeg failed");
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !s.failed) return;
  std::ostringstream msg;
  msg << s.output_path << ": ffmpeg ";
  if (WIFEXITED(status)) {
    msg << "exited with status " << WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    msg << "was killed by signal " << WTERMSIG(status);
  }
  if (s.failed) msg << " (stopped reading frames)";
  throw RenderError(msg.str());
}

long VideoEncoder::framesWritten() const { return impl_->frames_written.load(); }

double VideoEncoder::blockedSeconds() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->blocked_s;
}

}  // namespace rcmsim::render
