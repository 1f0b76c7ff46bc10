// Exception type thrown by the rendering library for bad input and failed external tools.
#pragma once

#include <stdexcept>
#include <string>

namespace rcmsim::render {

/// Error raised by rcmsim::render; what() is one line naming the offending field or file.
class RenderError : public std::runtime_error {
 public:
  /// Creates the error with a one-line message.
  explicit RenderError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace rcmsim::render
