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
  /// a list of any length (per-joint lists): its number of components for the rules; unset:
  /// `components` (3 for a vector, none for a scalar)
  std::function<int(const C&)> count;
  bool per_joint{false};  ///< one value per arm joint (the docs and tests say so)
  /// a rule that is not a Rule (a name's characters, a pose's finiteness), given the full key
  std::function<void(const Checker&, const std::string&, const C&)> check;
  /// whether the setting belongs to the section's shape (a path key of one path.type); unset:
  /// always. One that does not apply is an error when given, and is not checked or written.
  std::function<bool(const C&)> applies;
  std::string required;  ///< "path.type csv": missing while it applies is an error
  bool block{false};     ///< `text` is lines below "key:" (a list of points), not a value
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
const std::vector<Setting<PatientConfig>>& patientSettings();
/// The top-level keys (name, mode, duration, seed), `robot` and `path`.
const std::vector<Setting<Scenario>>& topLevelSettings();
const std::vector<Setting<RobotConfig>>& robotSettings();
const std::vector<Setting<PathConfig>>& pathSettings();
/// "path.type 'circle'": what decides which path keys apply.
std::string pathShape(const PathConfig& p);

/// The YAML text of a number (shortest round trip).
std::string yamlNumber(double v);

/// The full key of a setting ("control.lambda"; "name" at the top level, section "").
inline std::string fullKey(const std::string& section, const std::string& key) {
  return section.empty() ? key : section + "." + key;
}

/// The keys below the section: each setting's first segment, in table order.
template <typename C>
std::vector<std::string> settingHeads(const std::vector<Setting<C>>& settings) {
  std::vector<std::string> top;
  for (const Setting<C>& s : settings) {
    const std::string head = s.key.substr(0, s.key.find('.'));
    if (std::find(top.begin(), top.end(), head) == top.end()) top.push_back(head);
  }
  return top;
}

/// Reads every setting of `section` present in `node` into `c`, in table order (so that a
/// setting that decides the section's shape, path.type, is read before the keys it admits). A
/// key given that does not apply is refused with `shape(c)` ("path.type 'circle'") and the keys
/// that do; a required one missing is refused too. `node`'s own keys are not checked (see
/// readSettings).
template <typename C>
void readPresentSettings(const YamlContext& ctx, const YAML::Node& node, const std::string& section,
                         const std::vector<Setting<C>>& settings, C& c,
                         const std::function<std::string(const C&)>& shape = {}) {
  const auto applies = [&](const Setting<C>& s) { return !s.applies || s.applies(c); };
  const auto refuse = [&](const Setting<C>& s, const YAML::Node& at) {
    std::string keys;
    for (const Setting<C>& o : settings) {
      if (applies(o)) keys += (keys.empty() ? "" : ", ") + o.key;
    }
    ctx.fail(fullKey(section, s.key),
             "is not a key of " + (shape ? shape(c) : std::string("this section")) +
                 " (its keys: " + keys + ")",
             at);
  };
  for (const std::string& head : settingHeads(settings)) {
    const YAML::Node child = node[head];
    if (!child.IsDefined()) continue;
    std::vector<const Setting<C>*> below;
    for (const Setting<C>& s : settings) {
      if (s.key.rfind(head + ".", 0) == 0) below.push_back(&s);
    }
    if (below.empty()) {
      for (const Setting<C>& s : settings) {
        if (s.key != head) continue;
        if (!applies(s)) refuse(s, child);
        s.read(ctx, child, fullKey(section, head), c);
      }
      continue;
    }
    std::vector<std::string> names;
    for (const Setting<C>* s : below) names.push_back(s->key.substr(head.size() + 1));
    checkKeys(ctx, child, fullKey(section, head), names);
    for (const Setting<C>* s : below) {
      const YAML::Node n = child[s->key.substr(head.size() + 1)];
      if (!n.IsDefined()) continue;
      if (!applies(*s)) refuse(*s, n);
      s->read(ctx, n, fullKey(section, s->key), c);
    }
  }
  for (const Setting<C>& s : settings) {
    if (!s.required.empty() && applies(s) && !node[s.key].IsDefined()) {
      ctx.fail(fullKey(section, s.key), "missing (required for " + s.required + ")", node);
    }
  }
}

/// Reads every setting of `section` present in `node` (a map whose keys must be the settings'
/// first key segments), into `c`.
template <typename C>
void readSettings(const YamlContext& ctx, const YAML::Node& node, const std::string& section,
                  const std::vector<Setting<C>>& settings, C& c,
                  const std::function<std::string(const C&)>& shape = {}) {
  checkKeys(ctx, node, section, settingHeads(settings));
  readPresentSettings(ctx, node, section, settings, c, shape);
}

/// Applies one setting's rules to the value `v` of `key`.
template <typename C>
void checkRules(const Checker& check, const std::string& key, const Setting<C>& s, double v,
                double period) {
  for (const Rule& r : s.rules) {
    switch (r.kind) {
      case Rule::kPositive: check.positive(key, v, s.unit); break;
      case Rule::kNonNegative: check.nonNegative(key, v, s.unit); break;
      case Rule::kNegative: check.negative(key, v, s.unit); break;
      case Rule::kAtMost: check.atMost(key, v, r.a, s.unit); break;
      case Rule::kInRange: check.inRange(key, v, r.a, r.b, s.unit); break;
      case Rule::kOpenClosed: check.inOpenClosed(key, v, r.a, r.b, s.unit); break;
      case Rule::kEulerStable: check.eulerStable(key, v, period); break;
      case Rule::kIntRange:
        if (v < r.a || v > r.b) {
          check.fail(key, formatNumber(v) + " must be an integer in [" + formatNumber(r.a) + ", " +
                              formatNumber(r.b) + "]" + (s.unit.empty() ? "" : " " + s.unit));
        }
        break;
      case Rule::kFinite: check.finite(key, v, s.unit); break;
      case Rule::kEvenPixels: check.evenPixels(key, static_cast<int>(v)); break;
      case Rule::kIntAtLeast:
        if (v < r.a) {
          check.fail(key, formatNumber(v) + " must be >= " + formatNumber(r.a) +
                              (s.unit.empty() ? "" : " " + s.unit));
        }
        break;
    }
  }
}

/// Applies every setting's rules to `c` (its value, then each component of a vector or list,
/// key[i], then its own check); `period` is control.period (s) for kEulerStable. A setting that
/// does not apply is not checked.
template <typename C>
void checkSettings(const Checker& check, const std::string& section,
                   const std::vector<Setting<C>>& settings, const C& c, double period) {
  for (const Setting<C>& s : settings) {
    if (s.applies && !s.applies(c)) continue;
    const std::string key = fullKey(section, s.key);
    if (const std::optional<double> v = s.number(c)) checkRules(check, key, s, *v, period);
    const int n = s.count ? s.count(c) : (s.components > 1 ? s.components : 0);
    for (int i = 0; i < n; ++i) {
      if (const std::optional<double> v = s.component(c, i)) {
        checkRules(check, key + "[" + std::to_string(i) + "]", s, *v, period);
      }
    }
    if (s.check) s.check(check, key, c);
  }
}

/// Writes the section as YAML ("section:\n  key: value  # unit\n  sub:\n    key: ..."); the
/// top level (section "") is written without a header or indent.
template <typename C>
void writeSettings(std::ostream& y, const std::string& section,
                   const std::vector<Setting<C>>& settings, const C& c) {
  const auto written = [&](const Setting<C>& s) {
    if (s.applies && !s.applies(c)) return false;
    return s.written_unset || !s.is_set || s.is_set(c);
  };
  if (std::none_of(settings.begin(), settings.end(), written)) return;  // none set
  const std::string pad = section.empty() ? "" : "  ";
  if (!section.empty()) y << section << ":\n";
  std::string open;  // the subsection being written
  for (const Setting<C>& s : settings) {
    if (!written(s)) continue;
    const auto dot = s.key.find('.');
    std::string name = s.key;
    std::string indent = pad;
    if (dot != std::string::npos) {
      const std::string head = s.key.substr(0, dot);
      if (head != open) y << pad << head << ":\n";
      open = head;
      name = s.key.substr(dot + 1);
      indent = pad + "  ";
    } else {
      open.clear();
    }
    std::string comment;
    if (!s.comment.empty()) {
      comment = "  # " + s.comment;
    } else if (s.comment_unit && !s.unit.empty()) {
      comment = "  # " + s.unit;
    }
    if (s.block) {
      y << indent << name << ":" << comment << "\n" << s.text(c);
    } else {
      y << indent << name << ": " << s.text(c) << comment << "\n";
    }
  }
}

/// The range rules of the setting `name` in words ("> 0 and `lambda*period <= 2`").
std::string describeRules(const std::string& name, const std::vector<Rule>& rules);

}  // namespace rcmsim::scenario::detail
