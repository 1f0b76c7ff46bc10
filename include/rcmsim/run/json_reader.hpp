// Reads the JSON documents rcmsim writes (metrics.json) into a flat map of dotted keys.
#pragma once

#include <map>
#include <optional>
#include <string>

namespace rcmsim::run {

/// A JSON document flattened to "a.b.c" keys. Numbers are kept as doubles (rcmsim writes 17
/// significant digits, so they read back to the same bits), strings and booleans as text
/// ("true"/"false"), null as an empty optional. Array elements get ".0", ".1", ... keys.
class FlatJson {
 public:
  /// Parses `text`; throws std::runtime_error naming `source` and the offset on a syntax error.
  static FlatJson parse(const std::string& text, const std::string& source);
  /// Reads and parses a file; throws std::runtime_error naming the file.
  static FlatJson readFile(const std::string& path);
  /// True when the key exists (with any value, null included).
  bool has(const std::string& key) const { return values_.count(key) > 0; }
  /// The number at `key`; empty when missing, null or not a number.
  std::optional<double> number(const std::string& key) const;
  /// True when the key exists with the value null.
  bool isNull(const std::string& key) const {
    const auto it = values_.find(key);
    return it != values_.end() && it->second.is_null;
  }
  /// The text of a string or boolean at `key`; empty when missing or null.
  std::optional<std::string> text(const std::string& key) const;

 private:
  struct Value {
    bool is_null{false};
    bool is_number{false};
    double number{0.0};
    std::string text;
  };
  std::map<std::string, Value> values_;
  friend class JsonFlattener;
};

}  // namespace rcmsim::run
