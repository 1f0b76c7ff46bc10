// A minimal streaming JSON writer for metrics files (objects, numbers, strings, booleans, null).
#pragma once

#include <string>
#include <vector>

namespace rcmsim::run {

/// Builds a JSON document into a string. Numbers are written with 17 significant digits so they
/// round-trip to the same double; a non-finite number is written as null (JSON has no NaN).
/// Keys are written in insertion order. Misuse (a value without a key inside an object,
/// unbalanced end calls) throws std::logic_error.
class JsonWriter {
 public:
  explicit JsonWriter(int indent = 2) : indent_(indent) {}
  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  /// Sets the key of the next value (inside an object).
  JsonWriter& key(const std::string& k);
  JsonWriter& value(double x);
  JsonWriter& value(long long x);
  JsonWriter& value(int x) { return value(static_cast<long long>(x)); }
  JsonWriter& value(bool b);
  JsonWriter& value(const std::string& s);
  JsonWriter& value(const char* s) { return value(std::string(s)); }
  JsonWriter& null();
  /// The finished document; throws when objects or arrays are still open.
  const std::string& str() const;

  /// Escapes a string for JSON (quotes included).
  static std::string quote(const std::string& s);

 private:
  void beforeValue();
  void newline();
  std::string out_;
  std::vector<char> stack_;  // '{' or '['
  std::vector<bool> first_;
  bool have_key_{false};
  int indent_;
};

}  // namespace rcmsim::run
