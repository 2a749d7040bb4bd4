#include "cosim/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <type_traits>
#include <variant>

#include <yaml-cpp/yaml.h>

namespace standoff::cosim {
namespace {

using options::formatNumber;
using options::Key;

// Calls visit(keys) for the scenario's own keys and then each section: the one traversal behind
// the reader, --set, the writer, the checks and the listing.
template <class Self, class Visit>
void forEachKeySet(Self& s, Visit&& visit) {
  visit(s);
  Scenario::forEachSection(s, visit);
}

// Calls act(section, key) for the key called `name` (dotted); false when there is none.
template <class Self, class Act>
bool withKey(Self& s, const std::string& name, Act&& act) {
  bool found = false;
  forEachKeySet(s, [&](auto& section) {
    using S = std::decay_t<decltype(section)>;
    const std::string prefix = S::kSection;
    if (found) return;
    std::string leaf = name;
    if (!prefix.empty()) {
      if (name.rfind(prefix + ".", 0) != 0) return;
      leaf = name.substr(prefix.size() + 1);
    } else if (name.find('.') != std::string::npos) {
      return;
    }
    if (const Key<S>* key = options::findKey<S>(leaf)) {
      found = true;
      act(section, *key);
    }
  });
  return found;
}

bool isKey(const std::string& name) {
  const Scenario defaults;
  return withKey(defaults, name, [](const auto&, const auto&) {});
}

// Free text and enum names: verbatim in --set unless quoted.
template <class S>
bool takesText(const Key<S>& key) {
  return std::holds_alternative<std::string S::*>(key.field) ||
         std::holds_alternative<options::EnumField<S>>(key.field);
}

template <class S>
bool takesList(const Key<S>& key) {
  return std::holds_alternative<std::vector<double> S::*>(key.field);
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

double parseDouble(const std::string& key, const std::string& text) {
  const std::string t = trim(text);
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size() || !std::isfinite(v))
    throw ScenarioError("scenario key '" + key + "': '" + text + "' is not a finite number");
  return v;
}

int parseInt(const std::string& key, const std::string& text) {
  const double v = parseDouble(key, text);
  if (v != std::floor(v) || std::fabs(v) > 1e9)
    throw ScenarioError("scenario key '" + key + "': '" + text + "' is not an integer");
  return static_cast<int>(v);
}

bool parseBool(const std::string& key, const std::string& text) {
  const std::string t = trim(text);
  if (t == "true" || t == "1" || t == "yes" || t == "on") return true;
  if (t == "false" || t == "0" || t == "no" || t == "off") return false;
  throw ScenarioError("scenario key '" + key + "': '" + text + "' is not true or false");
}

std::vector<double> parseList(const std::string& key, const std::string& text) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) values.push_back(parseDouble(key, item));
  return values;
}

// Sets one key from its YAML value: the one parser behind both a scenario file and --set.
// Lists take a YAML sequence ([3, 4]) or comma-separated text (3,4).
template <class S>
void setFromNode(S& s, const Key<S>& key, const YAML::Node& value) {
  const std::string name = options::keyName(key);
  if (value.IsSequence()) {
    if (!takesList(key))
      throw ScenarioError("scenario key '" + name + "' takes a single value, not a list");
    std::vector<double> values;
    for (const auto& v : value) {
      if (!v.IsScalar())
        throw ScenarioError("scenario key '" + name + "': list items must be numbers");
      values.push_back(parseDouble(name, v.Scalar()));
    }
    s.*std::get<std::vector<double> S::*>(key.field) = values;
    return;
  }
  if (!value.IsScalar()) throw ScenarioError("scenario key '" + name + "' has no value");
  const std::string text = value.Scalar();
  std::visit(
      [&](const auto& field) {
        using F = std::decay_t<decltype(field)>;
        if constexpr (std::is_same_v<F, double S::*>) {
          s.*field = parseDouble(name, text);
        } else if constexpr (std::is_same_v<F, int S::*>) {
          s.*field = parseInt(name, text);
        } else if constexpr (std::is_same_v<F, bool S::*>) {
          s.*field = parseBool(name, text);
        } else if constexpr (std::is_same_v<F, std::string S::*>) {
          s.*field = text;
        } else if constexpr (std::is_same_v<F, std::vector<double> S::*>) {
          s.*field = parseList(name, text);
        } else {
          try {
            field.parse(s, name, text);
          } catch (const options::OptionError& e) {
            throw ScenarioError(std::string("scenario key ") + e.what());
          }
        }
      },
      key.field);
}

// The YAML value of `--set KEY=TEXT`, read as the same text would be in a scenario file.
YAML::Node overrideValue(const std::string& name, bool text_key, const std::string& text) {
  const std::string t = trim(text);
  // Free text stays verbatim unless quoted: a name may hold '#', ': ' or '[' without becoming a
  // comment, a mapping or a list.
  if (text_key && (t.empty() || (t[0] != '"' && t[0] != '\''))) return YAML::Node(t);
  YAML::Node node;
  try {
    node = YAML::Load(t);
  } catch (const YAML::Exception& e) {
    throw ScenarioError("--set " + name + ": '" + text + "' is not a YAML value (" + e.msg + ")");
  }
  if (node.IsNull() && !t.empty() && t != "~" && t != "null") return YAML::Node(t);
  return node;
}

[[noreturn]] void unknownKey(const std::string& name, const std::string& where) {
  std::string msg = where + "unknown scenario key '" + name + "'";
  // Suggest the keys of the same section, the commonest slip being a misspelt leaf.
  const auto dot = name.find('.');
  std::string section = dot == std::string::npos ? "" : name.substr(0, dot + 1);
  std::string near;
  for (const std::string& k : scenarioKeys())
    if (!section.empty() && k.rfind(section, 0) == 0) near += (near.empty() ? "" : ", ") + k;
  if (!near.empty()) msg += " (known in this section: " + near + ")";
  throw ScenarioError(msg);
}

// `seen` holds every key set so far, by its full dotted name: a key given twice (a repeated
// mapping key, which YAML forbids but yaml-cpp keeps, or `control.Ts` beside `control: {Ts}`)
// is refused, since silently keeping one of the two values runs a scenario the user did not write.
void applyYamlNode(Scenario& s, const YAML::Node& node, const std::string& prefix,
                   const std::string& file, std::set<std::string>& seen) {
  for (const auto& item : node) {
    const std::string name = prefix + item.first.as<std::string>();
    const YAML::Node& value = item.second;
    const bool known = isKey(name);
    if (!seen.insert(name).second)
      throw ScenarioError(file + ": scenario key '" + name + "' is given twice");
    if (value.IsMap() && !known) {
      applyYamlNode(s, value, name + ".", file, seen);
      continue;
    }
    if (!known) unknownKey(name, file + ": ");
    try {
      withKey(s, name, [&](auto& section, const auto& key) { setFromNode(section, key, value); });
    } catch (const ScenarioError& e) {
      throw ScenarioError(file + ": " + e.what());
    }
  }
}

template <class S>
void emitValue(YAML::Emitter& e, const S& s, const Key<S>& key) {
  std::visit(
      [&](const auto& field) {
        using F = std::decay_t<decltype(field)>;
        if constexpr (std::is_same_v<F, double S::*>) {
          e << formatNumber(s.*field);
        } else if constexpr (std::is_same_v<F, int S::*>) {
          e << s.*field;
        } else if constexpr (std::is_same_v<F, bool S::*>) {
          e << (s.*field ? "true" : "false");
        } else if constexpr (std::is_same_v<F, std::string S::*>) {
          // Always quoted: "null", "true" or "" must stay strings.
          e << YAML::DoubleQuoted << s.*field;
        } else if constexpr (std::is_same_v<F, std::vector<double> S::*>) {
          e << YAML::Flow << YAML::BeginSeq;
          for (double v : s.*field) e << formatNumber(v);
          e << YAML::EndSeq;
        } else {
          e << YAML::DoubleQuoted << field.name(s);
        }
      },
      key.field);
}

// Well-formed UTF-8 (no overlong forms, surrogates or code points above U+10FFFF): the name goes
// into summary.json, which JSON requires to be UTF-8.
bool isValidUtf8(const std::string& text) {
  size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    int extra = 0;
    uint32_t cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      extra = 1;
      cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2;
      cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      extra = 3;
      cp = c & 0x07;
    } else {
      return false;
    }
    if (i + extra >= text.size()) return false;  // truncated sequence
    for (int k = 1; k <= extra; ++k) {
      const auto d = static_cast<unsigned char>(text[i + k]);
      if ((d & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3F);
    }
    static constexpr uint32_t kMinForLength[] = {0, 0x80, 0x800, 0x10000};
    if (cp < kMinForLength[extra] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += extra + 1;
  }
  return true;
}

// The flown aircraft's speed and turn rate are first-order lags integrated by RK4 with step
// h = Ts / truth_substeps. RK4 on x' = -x / tau is stable only for h / tau < ~2.785; beyond it
// the truth diverges to inf/NaN. We ask for h / tau <= 2, a margin that also keeps the
// integration accurate enough to be worth reporting.
void checkLagStability(const Scenario& s, const char* name, double tau) {
  const double h = s.control.Ts / s.uav.truth_substeps;
  if (h / tau > 2.0)
    throw options::OptionError(
        std::string("'") + name + "' = " + formatNumber(tau) +
        " is too small for control.Ts / uav.truth_substeps = " + formatNumber(h) +
        " s: the RK4 truth integration would diverge " + "(needs " + name +
        " >= " + formatNumber(h / 2) + ", or more uav.truth_substeps)");
}

// The rules between sections; each section's own ranges and rules are its validate().
void checkAcrossSections(const Scenario& s) {
  if (s.placement.min_phase_gap_deg * s.uav.count > 360.0 * 0.9)
    throw options::OptionError("'placement.min_phase_gap_deg' is too large for uav.count");
  if (s.fault.uav >= s.uav.count)
    throw options::OptionError(
        "'fault.uav' = " + std::to_string(s.fault.uav) +
        " is not a slot of the team (uav.count = " + std::to_string(s.uav.count) + ")");
  if (!isValidUtf8(s.name)) throw options::OptionError("'name' is not valid UTF-8 text");
  checkLagStability(s, "uav.tau_v", s.uav.tau_v);
  checkLagStability(s, "uav.tau_w", s.uav.tau_w);
}

// A Markdown table cell: a '|' in the text would end it.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

Scenario loadScenario(const std::string& path) {
  // A FIFO would block the read forever and a directory "opens" on Linux: refuse both first.
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status))
    throw ScenarioError(path + ": cannot open scenario file: no such file");
  if (!std::filesystem::is_regular_file(status))
    throw ScenarioError(path + ": not a regular file (a scenario must be a YAML file)");
  std::ifstream in(path);
  if (!in) throw ScenarioError(path + ": cannot open scenario file");
  YAML::Node root;
  try {
    // All documents are read: a second one (after `---`) would otherwise be dropped silently.
    std::vector<YAML::Node> documents = YAML::LoadAll(in);
    // An empty document (a stray trailing `---`) holds nothing to drop.
    documents.erase(std::remove_if(documents.begin(), documents.end(),
                                   [](const YAML::Node& d) { return d.IsNull(); }),
                    documents.end());
    if (documents.size() > 1)
      throw ScenarioError(path + ": holds " + std::to_string(documents.size()) +
                          " YAML documents (separated by ---); a scenario is one mapping");
    if (!documents.empty()) root = documents.front();
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ": invalid YAML: " + e.what());
  }
  Scenario s;
  if (root.IsNull()) return s;
  if (!root.IsMap()) throw ScenarioError(path + ": a scenario file must be a YAML mapping of keys");
  try {
    std::set<std::string> seen;
    applyYamlNode(s, root, "", path, seen);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ": invalid value: " + e.what());
  }
  return s;
}

void applyOverride(Scenario& s, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ScenarioError("--set '" + assignment + "': expected KEY=VALUE");
  const std::string name = trim(assignment.substr(0, eq));
  if (!isKey(name)) unknownKey(name, "--set: ");
  try {
    withKey(s, name, [&](auto& section, const auto& key) {
      setFromNode(section, key, overrideValue(name, takesText(key), assignment.substr(eq + 1)));
    });
  } catch (const ScenarioError& e) {
    throw ScenarioError(std::string("--set: ") + e.what());
  }
}

void validateScenario(const Scenario& s) {
  try {
    options::checkRanges(s);
    Scenario::forEachSection(s, [](const auto& section) { section.validate(); });
    checkAcrossSections(s);
  } catch (const options::OptionError& e) {
    throw ScenarioError(std::string("scenario key ") + e.what());
  }
}

std::string scenarioToYaml(const Scenario& s) {
  // yaml-cpp's emitter quotes and escapes, so every string (quotes, backslashes, '#', ': ',
  // newlines, unicode) reads back as itself.
  YAML::Emitter e;
  e << YAML::BeginMap;
  forEachKeySet(s, [&](const auto& section) {
    using S = std::decay_t<decltype(section)>;
    const std::string name = S::kSection;
    if (!name.empty()) e << YAML::Key << name << YAML::Value << YAML::BeginMap;
    for (const Key<S>& key : S::keys()) {
      e << YAML::Key << key.name << YAML::Value;
      emitValue(e, section, key);
      if (*key.doc) e << YAML::Comment(key.doc);
    }
    if (!name.empty()) e << YAML::EndMap;
  });
  e << YAML::EndMap;
  if (!e.good())
    throw ScenarioError(std::string("scenario.yaml: cannot emit: ") + e.GetLastError());
  return "# standoff effective scenario: `standoff run --config THIS_FILE --seed N` repeats the "
         "run\n" +
         std::string(e.c_str()) + "\n";
}

std::vector<std::string> scenarioKeys() {
  std::vector<std::string> names;
  for (const ScenarioKeyInfo& k : scenarioKeyInfo()) names.push_back(k.name);
  return names;
}

std::vector<ScenarioKeyInfo> scenarioKeyInfo() {
  std::vector<ScenarioKeyInfo> keys;
  const Scenario defaults;
  forEachKeySet(defaults, [&](const auto& section) {
    using S = std::decay_t<decltype(section)>;
    for (const Key<S>& key : S::keys())
      keys.push_back({options::keyName(key), options::valueText(section, key),
                      options::acceptedText(key), key.doc});
  });
  return keys;
}

std::string scenarioKeyTable() {
  std::string table = "| key | default | accepts | meaning |\n|---|---|---|---|\n";
  for (const ScenarioKeyInfo& k : scenarioKeyInfo())
    table += "| `" + k.name + "` | " + cell(k.default_value) + " | " + cell(k.accepted) + " | " +
             cell(k.doc) + " |\n";
  return table;
}

}  // namespace standoff::cosim
