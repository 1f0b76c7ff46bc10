// Helpers for tests that drive the rcmsim executable as a user would.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rcmsim::testing {

/// Result of one command: exit status and what it printed.
struct CommandResult {
  int status{-1};
  std::string out;
  std::string err;
};

/// A scratch folder removed at the end of the test.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("rcmsim_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  std::string operator/(const std::string& child) const { return (path_ / child).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs `command` through sh with stdout and stderr captured in files of `scratch`.
inline CommandResult runShell(const std::string& command, const ScratchDir& scratch) {
  const std::string out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string full = command + " >" + out + " 2>" + err + " </dev/null";
  const int raw = std::system(full.c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}

/// Runs the rcmsim binary with `args` (already shell-quoted where needed).
inline CommandResult rcmsim(const std::string& args, const ScratchDir& scratch) {
  return runShell(std::string("'") + RCMSIM_BINARY + "' " + args, scratch);
}

/// Runs `rcmsim run` on the shipped scenario `file` (in RCMSIM_SCENARIO_DIR) with `options`
/// (shell-quoted where needed), writing its outputs to `out`.
inline CommandResult runShipped(const std::string& file, const std::string& options,
                                const std::string& out, const ScratchDir& scratch) {
  return rcmsim("run '" + std::string(RCMSIM_SCENARIO_DIR) + "/" + file + "' " + options +
                    " --out '" + out + "'",
                scratch);
}

/// Counts the lines of a string.
inline int lineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

/// Returns the numeric value of a top-level or nested key in metrics.json ("a.b.c"), by a small
/// search that is enough for the file rcmsim writes (keys are unique along each path).
inline double jsonNumber(const std::string& json, const std::string& dotted) {
  std::size_t pos = 0;
  std::string rest = dotted;
  while (true) {
    const auto dot = rest.find('.');
    const std::string key = "\"" + rest.substr(0, dot) + "\":";
    pos = json.find(key, pos);
    if (pos == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
    pos += key.size();
    if (dot == std::string::npos) break;
    rest = rest.substr(dot + 1);
  }
  return std::strtod(json.c_str() + pos, nullptr);
}

}  // namespace rcmsim::testing
