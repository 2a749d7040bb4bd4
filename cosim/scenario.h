#pragma once
// The scenario: every parameter of a chase (the paper's Table 1, the sensor noises of eqs. 67-68,
// radar options, initial placement, link, traffic), as sections with defaults, one struct per
// section beside the module that reads it, each listing its keys once (options/option_keys.h).
// Loaded from YAML, overridden with `--set key=value`, validated with errors that name the key,
// written back as the effective scenario.yaml and listed by `standoff run --help-scenario`: all
// of them iterate over the sections below. Keys are dotted paths (`nmpc.horizon`).
#include <stdexcept>
#include <string>
#include <vector>

#include "cosim/cosim_keys.h"
#include "cosim/link_options.h"
#include "cosim/placement_options.h"
#include "guidance/guidance_keys.h"
#include "options/option_keys.h"
#include "tracking/tracking_keys.h"

namespace standoff::cosim {

struct Scenario {
  // The one key outside a section.
  static constexpr const char* kSection = "";
  std::string name = "default";

  ControlSection control;
  TrackingSection
      tracker;  // the `tracking` keys (a member named tracking would hide the namespace)
  tracking::TargetModelSection target_model;
  tracking::RadarSection radar;
  tracking::EkfSection ekf;
  tracking::FusionSection fusion;
  guidance::UavSection uav;
  guidance::WindSection wind;
  guidance::StandoffSection standoff;
  guidance::NmpcSection nmpc;
  guidance::LvfgSection lvfg;
  LinkOptions link;
  FaultSection fault;
  PlacementOptions placement;
  TrafficSection traffic;

  // Calls visit(section) for each section, in scenario.yaml's order. A new section is a member
  // above and a line here; a new key is a line in its section's keys().
  template <class Self, class Visit>
  static void forEachSection(Self& s, Visit&& visit) {
    visit(s.control);
    visit(s.tracker);
    visit(s.target_model);
    visit(s.radar);
    visit(s.ekf);
    visit(s.fusion);
    visit(s.uav);
    visit(s.wind);
    visit(s.standoff);
    visit(s.nmpc);
    visit(s.lvfg);
    visit(s.link);
    visit(s.fault);
    visit(s.placement);
    visit(s.traffic);
  }

  static const std::vector<options::Key<Scenario>>& keys() {
    static const std::vector<options::Key<Scenario>> k = {
        {"name", &Scenario::name, "scenario name (free text)"},
    };
    return k;
  }
};

// Thrown for a bad scenario file, key or value; the message names the file and/or key.
struct ScenarioError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads a YAML scenario over the defaults (keys absent from the file keep their defaults).
Scenario loadScenario(const std::string& path);
// Applies one `key=value` override.
void applyOverride(Scenario& s, const std::string& assignment);
// Checks every range (each section's validate()) and the rules between sections; throws
// ScenarioError naming the first bad key.
void validateScenario(const Scenario& s);
// The effective scenario as YAML, every key present.
std::string scenarioToYaml(const Scenario& s);
// All known keys, for --help and error messages.
std::vector<std::string> scenarioKeys();

// One key as `standoff run --help-scenario` lists it.
struct ScenarioKeyInfo {
  std::string name;           // "nmpc.horizon"
  std::string default_value;  // "16"
  std::string accepted;       // "[1, 32]", "one of: paper, scaled_gradient, lm", ...
  std::string doc;
};
std::vector<ScenarioKeyInfo> scenarioKeyInfo();
// The keys as a Markdown table, one line per key: the listing of `--help-scenario` and of
// docs/scenario-keys.md.
std::string scenarioKeyTable();

}  // namespace standoff::cosim
