// Private: the settings declared once (Drake's Serialize() in spirit). Each entry of a section's
// list names its key, unit, doc line and range rules, and knows how to read, check and write its
// member; the loader, Scenario::validate(), toYaml() and settingsTable() walk the lists.
#pragma once

#include <algorithm>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "checker.hpp"
#include "rcmsim/scenario/enum_names.hpp"
#include "rcmsim/scenario/scenario.hpp"
#include "yaml_reader.hpp"

namespace rcmsim::scenario::detail {

/// A range rule of one numeric setting.
struct Rule {
  enum Kind {
    kPositive,     ///< > 0
    kNonNegative,  ///< >= 0
    kNegative,     ///< < 0
    kAtMost,       ///< <= a
    kInRange,      ///< in [a, b]
    kOpenClosed,   ///< in (a, b]
    kEulerStable,  ///< |x| * control.period <= 2
    kIntRange,     ///< an integer in [a, b]
    kFinite,       ///< a finite number
    kEvenPixels,   ///< an even integer in [16, 4096]
    kIntAtLeast,   ///< an integer >= a
  } kind;
  double a{0.0};
  double b{0.0};
};

/// One setting of a config struct C.
template <typename C>
struct Setting {
  std::string key;  ///< below the section: "lambda", "augmented.k_task"
  std::string unit;  ///< SI unit of messages, YAML comments and docs ("" none)
  std::string doc;   ///< one line
  std::vector<Rule> rules;
  bool comment_unit{true};  ///< the YAML line gets "# unit" (or "# comment")
  std::string comment;      ///< the YAML comment when it is not the unit ("m, world")
  bool written_unset{true};  ///< an unset optional is written (as the value used); else left out
  std::function<bool(const C&)> is_set;  ///< optional settings: set in the file (else always)
  std::string doc_unit;  ///< the docs' unit column when it is not `unit` ("bool")
  int components{1};  ///< 3 for a vector: the rules apply to each component, key[i]
  std::string default_doc;  ///< the default in the docs when it is not a value ("`-beta`")
  std::string choices;      ///< an enum's names ("`analytic` or `svd`"); empty otherwise
  /// reads the node into the member (full_key names it in messages)
  std::function<void(const YamlContext&, const YAML::Node&, const std::string&, C&)> read;
  /// the member as YAML text
  std::function<std::string(const C&)> text;
  /// the member as a number for the rules (nullopt: not set, or not a number)
  std::function<std::optional<double>(const C&)> number;
  /// a vector's component i for the rules
  std::function<std::optional<double>(const C&, int)> component;
};

/// The `control` section's settings, in the order the scenario YAML writes them.
const std::vector<Setting<ControlConfig>>& controlSettings();
/// The `sensing` section's settings.
const std::vector<Setting<SensingConfig>>& sensingSettings();
/// The other sections declared in the table.
const std::vector<Setting<KinematicConfig>>& kinematicSettings();
const std::vector<Setting<PhysicsConfig>>& physicsSettings();
const std::vector<Setting<ToolConfig>>& toolSettings();
const std::vector<Setting<TrocarConfig>>& trocarSettings();
const std::vector<Setting<WatchdogConfig>>& watchdogSettings();
const std::vector<Setting<OutputConfig>>& outputSettings();
const std::vector<Setting<DisturbanceConfig>>& disturbanceSettings();
const std::vector<Setting<ExpectConfig>>& expectSettings();

/// The YAML text of a number (shortest round trip).
std::string yamlNumber(double v);

/// Reads every setting of `section` present in `node` (a map whose keys must be the settings'
/// first key segments), into `c`.
template <typename C>
void readSettings(const YamlContext& ctx, const YAML::Node& node, const std::string& section,
                  const std::vector<Setting<C>>& settings, C& c) {
  std::vector<std::string> top;
  for (const Setting<C>& s : settings) {
    const std::string head = s.key.substr(0, s.key.find('.'));
    if (std::find(top.begin(), top.end(), head) == top.end()) top.push_back(head);
  }
  checkKeys(ctx, node, section, top);
  for (const std::string& head : top) {
    const YAML::Node child = node[head];
    if (!child.IsDefined()) continue;
    std::vector<const Setting<C>*> below;
    for (const Setting<C>& s : settings) {
      if (s.key.rfind(head + ".", 0) == 0) below.push_back(&s);
    }
    if (below.empty()) {
      for (const Setting<C>& s : settings) {
        if (s.key == head) s.read(ctx, child, section + "." + head, c);
      }
      continue;
    }
    std::vector<std::string> names;
    for (const Setting<C>* s : below) names.push_back(s->key.substr(head.size() + 1));
    checkKeys(ctx, child, section + "." + head, names);
    for (const Setting<C>* s : below) {
      const YAML::Node n = child[s->key.substr(head.size() + 1)];
      if (n.IsDefined()) s->read(ctx, n, section + "." + s->key, c);
    }
  }
}

/// Applies every setting's rules to `c`; `period` is control.period (s) for kEulerStable.
template <typename C>
void checkSettings(const Checker& check, const std::string& section,
                   const std::vector<Setting<C>>& settings, const C& c, double period) {
  for (const Setting<C>& s : settings) {
    for (int i = 0; i < s.components; ++i) {
    const std::optional<double> v = s.components == 1 ? s.number(c) : s.component(c, i);
    if (!v) continue;
    const std::string key =
        section + "." + s.key + (s.components == 1 ? "" : "[" + std::to_string(i) + "]");
    for (const Rule& r : s.rules) {
      switch (r.kind) {
        case Rule::kPositive: check.positive(key, *v, s.unit); break;
        case Rule::kNonNegative: check.nonNegative(key, *v, s.unit); break;
        case Rule::kNegative: check.negative(key, *v, s.unit); break;
        case Rule::kAtMost: check.atMost(key, *v, r.a, s.unit); break;
        case Rule::kInRange: check.inRange(key, *v, r.a, r.b, s.unit); break;
        case Rule::kOpenClosed: check.inOpenClosed(key, *v, r.a, r.b, s.unit); break;
        case Rule::kEulerStable: check.eulerStable(key, *v, period); break;
        case Rule::kIntRange:
          if (*v < r.a || *v > r.b) {
            check.fail(key, formatNumber(*v) + " must be an integer in [" + formatNumber(r.a) +
                                ", " + formatNumber(r.b) + "]" + (s.unit.empty() ? "" : " " + s.unit));
          }
          break;
        case Rule::kFinite: check.finite(key, *v, s.unit); break;
        case Rule::kEvenPixels: check.evenPixels(key, static_cast<int>(*v)); break;
        case Rule::kIntAtLeast:
          if (*v < r.a) {
            check.fail(key, formatNumber(*v) + " must be >= " + formatNumber(r.a) +
                                (s.unit.empty() ? "" : " " + s.unit));
          }
          break;
      }
    }
    }
  }
}

/// Writes the section as YAML ("section:\n  key: value  # unit\n  sub:\n    key: ...").
template <typename C>
void writeSettings(std::ostream& y, const std::string& section,
                   const std::vector<Setting<C>>& settings, const C& c) {
  bool any = false;
  for (const Setting<C>& s : settings) any = any || s.written_unset || !s.is_set || s.is_set(c);
  if (!any) return;  // a section of optional keys none of which is set
  y << section << ":\n";
  std::string open;  // the subsection being written
  for (const Setting<C>& s : settings) {
    if (!s.written_unset && s.is_set && !s.is_set(c)) continue;
    const auto dot = s.key.find('.');
    std::string name = s.key;
    std::string indent = "  ";
    if (dot != std::string::npos) {
      const std::string head = s.key.substr(0, dot);
      if (head != open) y << "  " << head << ":\n";
      open = head;
      name = s.key.substr(dot + 1);
      indent = "    ";
    } else {
      open.clear();
    }
    y << indent << name << ": " << s.text(c);
    if (!s.comment.empty()) {
      y << "  # " << s.comment;
    } else if (s.comment_unit && !s.unit.empty()) {
      y << "  # " << s.unit;
    }
    y << "\n";
  }
}

/// The range rules of the setting `name` in words ("> 0 and `lambda*period <= 2`").
std::string describeRules(const std::string& name, const std::vector<Rule>& rules);

}  // namespace rcmsim::scenario::detail
