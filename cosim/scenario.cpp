#include "cosim/scenario.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <variant>

#include <yaml-cpp/yaml.h>

namespace standoff::cosim {
namespace {

using DoubleField = double Scenario::*;
using IntField = int Scenario::*;
using BoolField = bool Scenario::*;
using StringField = std::string Scenario::*;
using ListField = std::vector<double> Scenario::*;
using Field = std::variant<DoubleField, IntField, BoolField, StringField, ListField>;

constexpr double kInf = std::numeric_limits<double>::infinity();

// One scenario key: where it lives, and the range (or the choices) it accepts.
struct Key {
  const char* name;
  Field field;
  double min = -kInf;
  double max = kInf;
  bool min_exclusive = false;
  std::vector<std::string> choices = {};
  const char* doc = "";
  bool max_exclusive = false;
};

const std::vector<Key>& keyTable() {
  static const std::vector<Key> keys = {
      {"name", &Scenario::name, -kInf, kInf, false, {}, "scenario name (free text)"},
      {"control.Ts", &Scenario::Ts, 0, 10, true, {}, "control and radar period, s"},
      {"control.sumo_step_s",
       &Scenario::sumo_step_s,
       0,
       1,
       true,
       {},
       "SUMO step, s; a whole number of milliseconds (SUMO's clock resolution)"},
      {"control.warmup_s",
       &Scenario::warmup_s,
       0,
       kInf,
       false,
       {},
       "metrics start at t >= warmup_s"},
      {"target_model.alpha", &Scenario::alpha, 0, 100, true, {}, "Singer correlation, 1/s"},
      {"target_model.sigma_a",
       &Scenario::sigma_a,
       0,
       100,
       true,
       {},
       "Singer acceleration sigma, m/s^2"},
      {"radar.sigma_r_m", &Scenario::radar_sigma_r_m, 0, 1e4, true, {}, "range noise per UAV, m"},
      {"radar.sigma_phi_deg",
       &Scenario::radar_sigma_phi_deg,
       0,
       90,
       true,
       {},
       "azimuth noise per UAV, deg"},
      {"radar.max_range_m", &Scenario::radar_max_range_m, 0, kInf, false, {}, "0 = unlimited"},
      {"radar.detection_probability", &Scenario::radar_detection_probability, 0, 1, true},
      {"ekf.init_velocity_sigma_mps", &Scenario::ekf_init_velocity_sigma_mps, 0, 1e3, true},
      {"ekf.init_acceleration_sigma_mps2", &Scenario::ekf_init_acceleration_sigma_mps2, 0, 1e3,
       true},
      // 1 would be an infinite chi-square gate: "no gate" is spelt 0.
      {"ekf.gate_probability",
       &Scenario::ekf_gate_probability,
       0,
       1,
       false,
       {},
       "0 = no gate; else below 1",
       true},
      {"fusion.enabled", &Scenario::fusion},
      {"uav.count", &Scenario::uavs, 2, 16},
      {"uav.v0", &Scenario::v0, 0, 500, true, {}, "nominal speed, m/s"},
      {"uav.vmax", &Scenario::vmax, 0, 500, true, {}, "|u_v - v0| limit, m/s; below uav.v0"},
      {"uav.wmax", &Scenario::wmax, 0, 10, true, {}, "|u_omega| limit, rad/s"},
      {"uav.tau_v",
       &Scenario::tau_v,
       0,
       100,
       true,
       {},
       "speed lag, s; >= control.Ts / (2 uav.truth_substeps) (RK4 stability)"},
      {"uav.tau_w",
       &Scenario::tau_w,
       0,
       100,
       true,
       {},
       "turn-rate lag, s; >= control.Ts / (2 uav.truth_substeps) (RK4 stability)"},
      {"uav.hard_limits",
       &Scenario::hard_limits,
       -kInf,
       kInf,
       false,
       {},
       "the aircraft saturates commands"},
      {"uav.truth_substeps", &Scenario::truth_substeps, 1, 1000},
      {"standoff.rd", &Scenario::rd, 0, 1e5, true, {}, "desired standoff distance, m"},
      {"standoff.rc", &Scenario::rc, 0, 1e4, true, {}, "collision radius, m"},
      {"nmpc.horizon", &Scenario::nmpc_horizon, 1, 32, false, {}, "N"},
      {"nmpc.solver", &Scenario::nmpc_solver, -kInf, kInf, false, {"paper", "lm"}},
      {"nmpc.prediction", &Scenario::nmpc_prediction, -kInf, kInf, false, {"euler", "exact_lag"}},
      {"nmpc.phase_term",
       &Scenario::nmpc_phase_term,
       -kInf,
       kInf,
       false,
       {"paper", "angular"},
       "paper: eq. 29's inner product (scaled by the ranges); angular: 1 - cos of the gap error"},
      {"nmpc.orbit_restart",
       &Scenario::nmpc_orbit_restart,
       -kInf,
       kInf,
       false,
       {},
       "also solve from the nominal orbit, keep the better"},
      {"nmpc.pr", &Scenario::nmpc_pr, 0, kInf},
      {"nmpc.pd", &Scenario::nmpc_pd, 0, kInf},
      {"nmpc.qr", &Scenario::nmpc_qr, -1, kInf, false, {}, "-1 = pr/N"},
      {"nmpc.qd", &Scenario::nmpc_qd, -1, kInf, false, {}, "-1 = pd/N"},
      {"nmpc.rv", &Scenario::nmpc_rv, 0, kInf},
      {"nmpc.rw", &Scenario::nmpc_rw, 0, kInf},
      {"nmpc.mu_v", &Scenario::nmpc_mu_v, 0, kInf},
      {"nmpc.mu_w", &Scenario::nmpc_mu_w, 0, kInf},
      {"nmpc.mu_c", &Scenario::nmpc_mu_c, 0, kInf},
      {"nmpc.max_iterations", &Scenario::nmpc_max_iterations, 1, 100000},
      {"nmpc.tolerance", &Scenario::nmpc_tolerance, 0, 1, true},
      {"nmpc.initial_step", &Scenario::nmpc_initial_step, 0, kInf, true},
      {"nmpc.step_shrink", &Scenario::nmpc_step_shrink, 0, 1, true},
      {"lvfg.kv", &Scenario::lvfg_kv, 0, kInf},
      {"lvfg.kw", &Scenario::lvfg_kw, 0, kInf},
      {"lvfg.exact_heading_rate", &Scenario::lvfg_exact_heading_rate},
      {"link.delay_steps", &Scenario::link_delay_steps, 0, 1000},
      {"link.loss_probability", &Scenario::link_loss_probability, 0, 1},
      {"link.burst_length", &Scenario::link_burst_length, 0, 1e4, false, {}, "mean steps; 0 = off"},
      {"link.timeout_steps", &Scenario::link_timeout_steps, 1, 1e6, false, {}, "> delay_steps"},
      {"fault.uav", &Scenario::fault_uav, -1, 15, false, {}, "slot lost; -1 = none"},
      {"fault.at_s",
       &Scenario::fault_at_s,
       0,
       kInf,
       false,
       {},
       "s since the target departed; after the run's end: never"},
      {"placement.min_range_factor", &Scenario::placement_min_range_factor, 0, 100, true},
      {"placement.max_range_factor", &Scenario::placement_max_range_factor, 0, 100, true},
      {"placement.min_phase_gap_deg", &Scenario::placement_min_phase_gap_deg, 0, 180},
      {"traffic.period_s",
       &Scenario::traffic_period_s,
       0,
       kInf,
       false,
       {},
       "0 = no background traffic; at most 1e6 trips per run"},
      // Upper bounds: SUMO steps through the whole warm-up, and the teleport time is passed to
      // SUMO as an int; neither may be unbounded.
      {"traffic.warmup_s", &Scenario::traffic_warmup_s, 0, 1e6, false, {}, "s, at most 1e6"},
      {"traffic.target_min_route_m", &Scenario::target_min_route_m, 0, 1e6},
      {"traffic.target_continuous", &Scenario::target_continuous},
      {"traffic.time_to_teleport_s",
       &Scenario::time_to_teleport_s,
       -1,
       1e6,
       false,
       {},
       "-1 = never teleport"},
  };
  return keys;
}

const Key* findKey(const std::string& name) {
  for (const Key& k : keyTable())
    if (name == k.name) return &k;
  return nullptr;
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
void setFromNode(Scenario& s, const Key& key, const YAML::Node& value) {
  const std::string name = key.name;
  if (value.IsSequence()) {
    if (!std::holds_alternative<ListField>(key.field))
      throw ScenarioError("scenario key '" + name + "' takes a single value, not a list");
    std::vector<double> values;
    for (const auto& v : value) {
      if (!v.IsScalar())
        throw ScenarioError("scenario key '" + name + "': list items must be numbers");
      values.push_back(parseDouble(name, v.Scalar()));
    }
    s.*std::get<ListField>(key.field) = values;
    return;
  }
  if (!value.IsScalar()) throw ScenarioError("scenario key '" + name + "' has no value");
  const std::string text = value.Scalar();
  std::visit(
      [&](auto field) {
        using F = decltype(field);
        if constexpr (std::is_same_v<F, DoubleField>) {
          s.*field = parseDouble(name, text);
        } else if constexpr (std::is_same_v<F, IntField>) {
          s.*field = parseInt(name, text);
        } else if constexpr (std::is_same_v<F, BoolField>) {
          s.*field = parseBool(name, text);
        } else if constexpr (std::is_same_v<F, StringField>) {
          s.*field = text;
        } else {
          s.*field = parseList(name, text);
        }
      },
      key.field);
}

// The YAML value of `--set KEY=TEXT`, read as the same text would be in a scenario file.
YAML::Node overrideValue(const Key& key, const std::string& text) {
  const std::string t = trim(text);
  // Free text stays verbatim unless quoted: a name may hold '#', ': ' or '[' without becoming a
  // comment, a mapping or a list.
  if (std::holds_alternative<StringField>(key.field) &&
      (t.empty() || (t[0] != '"' && t[0] != '\'')))
    return YAML::Node(t);
  YAML::Node node;
  try {
    node = YAML::Load(t);
  } catch (const YAML::Exception& e) {
    throw ScenarioError("--set " + std::string(key.name) + ": '" + text +
                        "' is not a YAML value (" + e.msg + ")");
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
  for (const Key& k : keyTable())
    if (!section.empty() && std::string(k.name).rfind(section, 0) == 0)
      near += (near.empty() ? "" : ", ") + std::string(k.name);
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
    const Key* key = findKey(name);
    if (!seen.insert(name).second)
      throw ScenarioError(file + ": scenario key '" + name + "' is given twice");
    if (value.IsMap() && !key) {
      applyYamlNode(s, value, name + ".", file, seen);
      continue;
    }
    if (!key) unknownKey(name, file + ": ");
    try {
      setFromNode(s, *key, value);
    } catch (const ScenarioError& e) {
      throw ScenarioError(file + ": " + e.what());
    }
  }
}

// Shortest text that reads back to the same double (0.1, not 0.10000000000000001).
std::string formatDouble(double v) {
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

void checkRange(const Key& key, double v) {
  const bool below = key.min_exclusive ? v <= key.min : v < key.min;
  const bool above = key.max_exclusive ? v >= key.max : v > key.max;
  if (below || above) {
    std::string range = std::string(key.min_exclusive ? "(" : "[") + formatDouble(key.min) + ", " +
                        formatDouble(key.max) + (key.max_exclusive ? ")" : "]");
    throw ScenarioError("scenario key '" + std::string(key.name) + "' = " + formatDouble(v) +
                        " is out of range " + range);
  }
}

void emitValue(YAML::Emitter& e, const Scenario& s, const Key& key) {
  std::visit(
      [&](auto field) {
        using F = decltype(field);
        if constexpr (std::is_same_v<F, DoubleField>) {
          e << formatDouble(s.*field);
        } else if constexpr (std::is_same_v<F, IntField>) {
          e << s.*field;
        } else if constexpr (std::is_same_v<F, BoolField>) {
          e << (s.*field ? "true" : "false");
        } else if constexpr (std::is_same_v<F, StringField>) {
          // Always quoted: "null", "true" or "" must stay strings.
          e << YAML::DoubleQuoted << s.*field;
        } else {
          e << YAML::Flow << YAML::BeginSeq;
          for (double v : s.*field) e << formatDouble(v);
          e << YAML::EndSeq;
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

// SUMO 1.15 keeps time as integer milliseconds and rounds --step-length to them, so a step that
// is not a whole number of ms would make SUMO's clock and ours drift apart. With both the step and
// Ts whole ms, Ts / step is an exact integer and every clock is an integer step count.
void checkClock(const Scenario& s) {
  const double step_ms = s.sumo_step_s * 1000.0;
  if (std::fabs(step_ms - std::round(step_ms)) > 1e-6 * std::max(1.0, step_ms) ||
      std::round(step_ms) < 1)
    throw ScenarioError("scenario key 'control.sumo_step_s' = " + formatDouble(s.sumo_step_s) +
                        " is not a whole number of milliseconds (SUMO's time resolution)");
  const double ts_ms = s.Ts * 1000.0;
  if (std::fabs(ts_ms - std::round(ts_ms)) > 1e-6 * std::max(1.0, ts_ms) ||
      static_cast<long long>(std::round(ts_ms)) % static_cast<long long>(std::round(step_ms)) != 0)
    throw ScenarioError(
        "scenario key 'control.Ts' must be a whole multiple of control.sumo_step_s");
}

// The flown aircraft's speed and turn rate are first-order lags integrated by RK4 with step
// h = Ts / truth_substeps. RK4 on x' = -x / tau is stable only for h / tau < ~2.785; beyond it
// the truth diverges to inf/NaN. We ask for h / tau <= 2, a margin that also keeps the
// integration accurate enough to be worth reporting.
void checkLagStability(const Scenario& s, const char* name, double tau) {
  const double h = s.Ts / s.truth_substeps;
  if (h / tau > 2.0)
    throw ScenarioError(std::string("scenario key '") + name + "' = " + formatDouble(tau) +
                        " is too small for control.Ts / uav.truth_substeps = " + formatDouble(h) +
                        " s: the RK4 truth integration would diverge (needs " + name +
                        " >= " + formatDouble(h / 2) + ", or more uav.truth_substeps)");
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
  const Key* key = findKey(name);
  if (!key) unknownKey(name, "--set: ");
  try {
    setFromNode(s, *key, overrideValue(*key, assignment.substr(eq + 1)));
  } catch (const ScenarioError& e) {
    throw ScenarioError(std::string("--set: ") + e.what());
  }
}

void validateScenario(const Scenario& s) {
  for (const Key& key : keyTable()) {
    std::visit(
        [&](auto field) {
          using F = decltype(field);
          if constexpr (std::is_same_v<F, DoubleField> || std::is_same_v<F, IntField>) {
            checkRange(key, static_cast<double>(s.*field));
          } else if constexpr (std::is_same_v<F, StringField>) {
            if (!key.choices.empty()) {
              bool ok = false;
              std::string list;
              for (const auto& c : key.choices) {
                ok = ok || c == s.*field;
                list += (list.empty() ? "" : ", ") + c;
              }
              if (!ok)
                throw ScenarioError("scenario key '" + std::string(key.name) + "' = '" + s.*field +
                                    "' is not one of: " + list);
            }
          } else if constexpr (std::is_same_v<F, ListField>) {
            if ((s.*field).empty())
              throw ScenarioError("scenario key '" + std::string(key.name) +
                                  "' needs at least one value");
            for (double v : s.*field) checkRange(key, v);
          }
        },
        key.field);
  }
  if (s.placement_max_range_factor < s.placement_min_range_factor)
    throw ScenarioError(
        "scenario key 'placement.max_range_factor' is below placement.min_range_factor");
  if (s.placement_min_phase_gap_deg * s.uavs > 360.0 * 0.9)
    throw ScenarioError("scenario key 'placement.min_phase_gap_deg' is too large for uav.count");
  if (s.fault_uav >= s.uavs)
    throw ScenarioError("scenario key 'fault.uav' = " + std::to_string(s.fault_uav) +
                        " is not a slot of the team (uav.count = " + std::to_string(s.uavs) + ")");
  if (s.link_timeout_steps <= s.link_delay_steps)
    throw ScenarioError(
        "scenario key 'link.timeout_steps' must exceed link.delay_steps (else every partner would "
        "always look lost)");
  // Gilbert-Elliott: a burst ends with probability 1/L per step, so it lasts at least one step,
  // and the loss fraction p needs P(good -> bad) = p / ((1 - p) L) <= 1.
  const double L = s.link_burst_length;
  if (L > 0 && L < 1)
    throw ScenarioError("scenario key 'link.burst_length' must be 0 or at least 1 step");
  if (L > 0 && s.link_loss_probability > L / (L + 1))
    throw ScenarioError(
        "scenario key 'link.burst_length' is too short for link.loss_probability (needs "
        "loss_probability <= L / (L + 1))");
  if (!isValidUtf8(s.name)) throw ScenarioError("scenario key 'name' is not valid UTF-8 text");
  checkClock(s);
  // The aircraft flies at v0 + u_v with |u_v| <= vmax: vmax >= v0 would allow zero or negative
  // airspeed, which the dynamics and the guidance laws cannot represent.
  if (s.vmax >= s.v0)
    throw ScenarioError("scenario key 'uav.vmax' = " + formatDouble(s.vmax) +
                        " must be below uav.v0 = " + formatDouble(s.v0) +
                        " (the aircraft would fly at zero or negative speed)");
  checkLagStability(s, "uav.tau_v", s.tau_v);
  checkLagStability(s, "uav.tau_w", s.tau_w);
}

std::string scenarioToYaml(const Scenario& s) {
  // yaml-cpp's emitter quotes and escapes, so every string (quotes, backslashes, '#', ': ',
  // newlines, unicode) reads back as itself.
  YAML::Emitter e;
  e << YAML::BeginMap;
  std::string section;
  for (const Key& key : keyTable()) {
    const std::string name = key.name;
    const auto dot = name.find('.');
    const std::string sec = dot == std::string::npos ? "" : name.substr(0, dot);
    if (sec != section) {
      if (!section.empty()) e << YAML::EndMap;
      if (!sec.empty()) e << YAML::Key << sec << YAML::Value << YAML::BeginMap;
      section = sec;
    }
    e << YAML::Key << (dot == std::string::npos ? name : name.substr(dot + 1)) << YAML::Value;
    emitValue(e, s, key);
    if (*key.doc) e << YAML::Comment(key.doc);
  }
  if (!section.empty()) e << YAML::EndMap;
  e << YAML::EndMap;
  if (!e.good())
    throw ScenarioError(std::string("scenario.yaml: cannot emit: ") + e.GetLastError());
  return "# standoff effective scenario: `standoff run --config THIS_FILE --seed N` repeats the "
         "run\n" +
         std::string(e.c_str()) + "\n";
}

std::vector<std::string> scenarioKeys() {
  std::vector<std::string> names;
  for (const Key& k : keyTable()) names.push_back(k.name);
  return names;
}

}  // namespace standoff::cosim
