#include "message_format.hpp"

#include <sstream>

namespace rcmsim::scenario::detail {

std::string formatNumber(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

std::string formatVector(const Eigen::Vector3d& v) {
  return "(" + formatNumber(v.x()) + ", " + formatNumber(v.y()) + ", " + formatNumber(v.z()) + ")";
}

std::string overrideNote(const std::vector<ParamOverride>& overrides, const std::string& key) {
  for (const ParamOverride& o : overrides) {
    const std::string& k = o.key;
    // the error key is the override key, or lies under it (k + "." or k + "[")
    const bool under = key.size() > k.size() && key.compare(0, k.size(), k) == 0 &&
                       (key[k.size()] == '.' || key[k.size()] == '[');
    // or the override lies under the error key (e.g. an unknown key reported at its parent)
    const bool above = k.size() > key.size() && k.compare(0, key.size(), key) == 0 &&
                       (k[key.size()] == '.' || k[key.size()] == '[');
    if (k == key || under || above) return " (set by --param)";
  }
  return "";
}

}  // namespace rcmsim::scenario::detail
