#include "rcmsim/app/arg_parser.hpp"

#include <cmath>
#include <cstdlib>

namespace rcmsim::app {

ParsedArgs ParsedArgs::parse(const std::vector<std::string>& args, const std::set<std::string>& flags,
                             const std::set<std::string>& valued,
                             const std::set<std::string>& repeatable) {
  ParsedArgs p;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string a = args[i];
    if (a.size() < 2 || a.compare(0, 2, "--") != 0) {
      p.positional.push_back(a);
      continue;
    }
    std::string val;
    bool inline_val = false;
    if (const auto eq = a.find('='); eq != std::string::npos) {
      val = a.substr(eq + 1);
      a = a.substr(0, eq);
      inline_val = true;
    }
    if (flags.count(a)) {
      if (inline_val) throw UsageError(a + " takes no value");
      p.flags.insert(a);
    } else if (valued.count(a) || repeatable.count(a)) {
      if (!inline_val) {
        if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
        val = args[++i];
      }
      // an empty value (--junit '', --tolerance=) is never meant: no option takes one
      if (val.empty()) throw UsageError(a + " needs a value, got ''");
      auto& list = p.values[a];
      if (!list.empty() && !repeatable.count(a)) throw UsageError(a + " given twice");
      list.push_back(val);
    } else {
      throw UsageError("unknown option '" + a + "' (see --help)");
    }
  }
  return p;
}

std::string ParsedArgs::value(const std::string& option, const std::string& fallback) const {
  auto it = values.find(option);
  return it == values.end() || it->second.empty() ? fallback : it->second.front();
}

std::vector<std::string> ParsedArgs::all(const std::string& option) const {
  auto it = values.find(option);
  return it == values.end() ? std::vector<std::string>{} : it->second;
}

double parseDouble(const std::string& text, const std::string& option) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) {
    throw UsageError(option + ": '" + text + "' is not a finite number");
  }
  return v;
}

long long parsePositiveInt(const std::string& text, const std::string& option) {
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v <= 0) {
    throw UsageError(option + ": '" + text + "' is not a positive integer");
  }
  return v;
}

}  // namespace rcmsim::app
