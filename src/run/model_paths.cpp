#include "rcmsim/run/model_paths.hpp"

#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace rcmsim::run {
namespace {

bool hasModels(const std::filesystem::path& dir) {
  std::error_code ec;
  return std::filesystem::is_regular_file(dir / "arm.urdf", ec) &&
         std::filesystem::is_regular_file(dir / "world.xml.in", ec);
}

}  // namespace

std::string findModelDir() {
  if (const char* env = std::getenv("RCMSIM_MODEL_DIR"); env && *env) {
    if (!hasModels(env)) {
      throw std::runtime_error(std::string("RCMSIM_MODEL_DIR=") + env +
                               ": no arm.urdf and world.xml.in there");
    }
    return env;
  }
#ifdef RCMSIM_SOURCE_MODEL_DIR
  if (hasModels(RCMSIM_SOURCE_MODEL_DIR)) return RCMSIM_SOURCE_MODEL_DIR;
#endif
  char exe[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    exe[n] = '\0';
    const auto installed =
        std::filesystem::path(exe).parent_path().parent_path() / "share" / "rcmsim" / "models";
    if (hasModels(installed)) return installed.string();
  }
  throw std::runtime_error(
      "cannot find the rcmsim models folder (set RCMSIM_MODEL_DIR to the folder holding arm.urdf "
      "and world.xml.in)");
}

}  // namespace rcmsim::run
