#include "rcmsim/app/sweep_grid.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <set>
#include <stdexcept>

namespace rcmsim::app {
namespace {

double number(const std::string& text, const std::string& key, const char* what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) {
    throw std::invalid_argument("--param " + key + ": " + what + " '" + text + "' is not a finite number");
  }
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto pos = s.find(sep, start);
    out.push_back(s.substr(start, pos == std::string::npos ? std::string::npos : pos - start));
    if (pos == std::string::npos) break;
    start = pos + 1;
  }
  return out;
}

}  // namespace

std::string formatDouble(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

SweepAxis parseSweepAxis(const std::string& kv) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw std::invalid_argument("--param '" + kv + "': expected KEY=SPEC (START:STOP:N, START:STOP:Nlog or A,B,C)");
  }
  SweepAxis axis;
  axis.key = kv.substr(0, eq);
  const std::string spec = kv.substr(eq + 1);
  if (spec.empty()) throw std::invalid_argument("--param " + axis.key + ": empty SPEC");
  const auto parts = split(spec, ':');
  if (parts.size() == 3) {
    const double a = number(parts[0], axis.key, "START");
    const double b = number(parts[1], axis.key, "STOP");
    std::string n_text = parts[2];
    const bool log = n_text.size() > 3 && n_text.compare(n_text.size() - 3, 3, "log") == 0;
    if (log) n_text.resize(n_text.size() - 3);
    char* end = nullptr;
    const long n = std::strtol(n_text.c_str(), &end, 10);
    if (n_text.empty() || *end != '\0' || n < 1 || n > 1000000) {
      throw std::invalid_argument("--param " + axis.key + ": N '" + parts[2] + "' must be an integer in [1, 1000000] (optionally followed by 'log')");
    }
    if (log && !(a > 0.0 && b > 0.0)) {
      throw std::invalid_argument("--param " + axis.key + ": log spacing needs START > 0 and STOP > 0");
    }
    if (n == 1 && a != b) {
      throw std::invalid_argument("--param " + axis.key + ": N = 1 needs START == STOP");
    }
    if (n > 1 && a == b) {
      throw std::invalid_argument("--param " + axis.key + ": START == STOP gives one value " + std::to_string(n) +
                                  " times; use N = 1");
    }
    for (long i = 0; i < n; ++i) {
      double v;
      if (i == 0) {
        v = a;
      } else if (i == n - 1) {
        v = b;  // both ends exactly as given
      } else if (log) {
        v = std::exp(std::log(a) + (std::log(b) - std::log(a)) * static_cast<double>(i) / static_cast<double>(n - 1));
      } else {
        v = a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1);
      }
      // values that round to the same text would run the same point twice
      if (!axis.values.empty() && formatDouble(v) == axis.values.back()) {
        throw std::invalid_argument("--param " + axis.key + ": '" + spec + "' gives the value " + formatDouble(v) +
                                    " twice; use fewer points");
      }
      axis.values.push_back(formatDouble(v));
    }
  } else if (parts.size() == 1) {
    for (const auto& item : split(spec, ',')) {
      if (item.empty()) throw std::invalid_argument("--param " + axis.key + ": empty item in list '" + spec + "'");
      // the same value twice would run the same point twice: refused, as numbers ("1" and
      // "1.0") or as text
      for (const std::string& prev : axis.values) {
        char* e1 = nullptr;
        char* e2 = nullptr;
        const double x = std::strtod(prev.c_str(), &e1), y = std::strtod(item.c_str(), &e2);
        const bool numbers = e1 != prev.c_str() && *e1 == '\0' && e2 != item.c_str() && *e2 == '\0';
        if (numbers ? x == y : prev == item) {
          throw std::invalid_argument("--param " + axis.key + ": the value '" + item + "' is listed twice in '" +
                                      spec + "'");
        }
      }
      axis.values.push_back(item);
    }
  } else {
    throw std::invalid_argument("--param " + axis.key + ": SPEC '" + spec + "' must be START:STOP:N, START:STOP:Nlog or A,B,C");
  }
  return axis;
}

SweepGrid::SweepGrid(std::vector<SweepAxis> axes) : axes_(std::move(axes)) {
  if (axes_.empty()) throw std::invalid_argument("sweep needs at least one --param KEY=SPEC");
  std::set<std::string> keys;
  for (const auto& a : axes_) {
    if (!keys.insert(a.key).second) throw std::invalid_argument("--param " + a.key + ": given twice");
    if (a.values.empty()) throw std::invalid_argument("--param " + a.key + ": no values");
    size_ *= static_cast<long long>(a.values.size());
    if (size_ > 1000000000LL) throw std::invalid_argument("sweep grid has more than 10^9 points");
  }
}

std::vector<std::string> SweepGrid::pointValues(long long i) const {
  std::vector<std::string> v(axes_.size());
  for (std::size_t a = axes_.size(); a-- > 0;) {
    const auto n = static_cast<long long>(axes_[a].values.size());
    v[a] = axes_[a].values[static_cast<std::size_t>(i % n)];
    i /= n;
  }
  return v;
}

std::pair<long long, long long> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  char* e1 = nullptr;
  char* e2 = nullptr;
  if (slash != std::string::npos) {
    const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
    const long long i = std::strtoll(a.c_str(), &e1, 10);
    const long long n = std::strtoll(b.c_str(), &e2, 10);
    if (!a.empty() && !b.empty() && *e1 == '\0' && *e2 == '\0' && n >= 1 && i >= 1 && i <= n) return {i, n};
  }
  throw std::invalid_argument("--shard '" + text + "': expected I/N with 1 <= I <= N");
}

std::vector<long long> shardPoints(long long grid_size, long long shard_index, long long shard_count) {
  std::vector<long long> pts;
  for (long long i = shard_index - 1; i < grid_size; i += shard_count) pts.push_back(i);
  return pts;
}

}  // namespace rcmsim::app
