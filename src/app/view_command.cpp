// `rcmsim view`: starts the viewer executable beside this one, so that rcmsim itself links no
// display library.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "rcmsim/app/arg_parser.hpp"
#include "rcmsim/app/commands.hpp"
#include "rcmsim/run/exit_code.hpp"

namespace rcmsim::app {

int viewCommand(const Args& raw) {
  try {
    const ParsedArgs a = parseCommandArgs("view", raw);
    if (a.positional.size() != 1) throw UsageError("view needs exactly one SCENARIO file or RUN_DIR (see --help)");
  } catch (const UsageError& e) {
    printError(e.what());
    return run::toInt(run::ExitCode::kUsage);
  }
  // rcmsim-view lives beside rcmsim, in the build tree and once installed
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path viewer = self.parent_path() / "rcmsim-view";
  if (ec || !std::filesystem::is_regular_file(viewer, ec)) {
    printError("view: the viewer " + viewer.string() +
               " is not built: install libglfw3-dev (tools/install-deps.sh) and build again");
    return run::toInt(run::ExitCode::kBadInput);
  }
  std::vector<std::string> args{"rcmsim-view"};
  args.insert(args.end(), raw.begin(), raw.end());
  std::vector<char*> argv;
  for (std::string& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  ::execv(viewer.c_str(), argv.data());
  printError("view: cannot start " + viewer.string() + ": " + std::strerror(errno));
  return run::toInt(run::ExitCode::kBadInput);
}

}  // namespace rcmsim::app
