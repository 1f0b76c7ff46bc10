// A small strict parser for the subcommands' options.
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace rcmsim::app {

/// Thrown for a bad command line (exit status 1).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses `--flag`, `--option VALUE` (also `--option=VALUE`) and positional arguments. Options
/// listed as repeatable may appear several times. An unknown option throws UsageError.
struct ParsedArgs {
  std::vector<std::string> positional;
  std::set<std::string> flags;
  std::map<std::string, std::vector<std::string>> values;

  /// Parses args against the allowed flags and valued options (names with the leading "--").
  static ParsedArgs parse(const std::vector<std::string>& args, const std::set<std::string>& flags,
                          const std::set<std::string>& valued,
                          const std::set<std::string>& repeatable = {});
  /// True when the flag was given.
  bool has(const std::string& flag) const { return flags.count(flag) > 0; }
  /// The value of a single-valued option, or `fallback` when absent.
  std::string value(const std::string& option, const std::string& fallback = "") const;
  /// All values of a repeatable option.
  std::vector<std::string> all(const std::string& option) const;
};

/// Parses a finite double or throws UsageError naming the option.
double parseDouble(const std::string& text, const std::string& option);
/// Parses a positive integer or throws UsageError naming the option.
long long parsePositiveInt(const std::string& text, const std::string& option);

}  // namespace rcmsim::app
