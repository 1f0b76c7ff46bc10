#include "rcmsim/scenario/scenario_error.hpp"

#include <utility>

namespace rcmsim::scenario {
namespace {

std::string composeMessage(const std::string& file, const std::string& key,
                           const std::string& message) {
  std::string out = file + ": ";
  if (!key.empty()) out += key + ": ";
  out += message;
  // keep the message on one line whatever a library put into it
  for (char& c : out) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return out;
}

}  // namespace

ScenarioError::ScenarioError(std::string file, std::string key, const std::string& message,
                             int line)
    : std::runtime_error(composeMessage(file, key, message)),
      file_(std::move(file)),
      key_(std::move(key)),
      line_(line) {}

}  // namespace rcmsim::scenario
