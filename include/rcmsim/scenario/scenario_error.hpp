// The one exception type of the scenario area: bad user input, reported as one line.
#pragma once

#include <stdexcept>
#include <string>

namespace rcmsim::scenario {

/// Thrown for any bad scenario input (missing file, YAML syntax, unknown key, wrong type, value out
/// of range, unusable path, unreachable trocar ...). what() is ONE line of the form
/// `<file>: <key path>: <message>`, e.g. `scenarios/x.yaml: trocar.stiffness: -3 must be > 0 N/m`;
/// when no key applies (missing file, YAML syntax error) the key part is left out.
class ScenarioError : public std::runtime_error {
 public:
  /// Builds the one-line message from the file, the key path (may be empty) and the problem.
  ScenarioError(std::string file, std::string key, const std::string& message, int line = 0);

  /// The file (or source name) the bad input came from.
  const std::string& file() const { return file_; }
  /// The key path, e.g. "robot.initial_q[3]"; empty for file-level errors.
  const std::string& key() const { return key_; }
  /// The 1-based line in the file where known (YAML syntax errors, CSV rows), else 0.
  int line() const { return line_; }

 private:
  std::string file_;
  std::string key_;
  int line_{0};
};

}  // namespace rcmsim::scenario
