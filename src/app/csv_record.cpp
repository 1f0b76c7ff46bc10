#include "rcmsim/app/csv_record.hpp"

namespace rcmsim::app {

bool splitCsvRecord(const std::string& line, std::vector<std::string>& fields) {
  fields.clear();
  std::string f;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        f += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        f += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(f);
      f.clear();
    } else if (c != '\r') {
      f += c;
    }
  }
  fields.push_back(f);
  return !quoted;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string r = "\"";
  for (char c : s) {
    if (c == '"') r += '"';
    r += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return r + "\"";
}

}  // namespace rcmsim::app
