#include "cosim/scenario.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "cosim/metrics_observer.h"
#include "cosim/team.h"

namespace standoff::cosim {
namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

// Every key's value, read through the sections' member pointers (not through the writer).
std::map<std::string, std::string> valuesOf(const Scenario& s) {
  std::map<std::string, std::string> values;
  auto add = [&](const auto& section) {
    using S = std::decay_t<decltype(section)>;
    for (const options::Key<S>& key : S::keys())
      values[options::keyName(key)] = options::valueText(section, key);
  };
  add(s);
  Scenario::forEachSection(s, add);
  return values;
}

TEST(Scenario, DefaultsAreValidAndMatchTableOne) {
  Scenario s;
  EXPECT_NO_THROW(validateScenario(s));
  EXPECT_DOUBLE_EQ(s.control.Ts, 0.5);
  EXPECT_DOUBLE_EQ(s.standoff.rd, 500);
  // Table 1's phase weight; the standoff weight and the cost-to-go are the measured defaults.
  EXPECT_DOUBLE_EQ(s.nmpc.pd, 5e6);
  EXPECT_DOUBLE_EQ(s.nmpc.stagePhaseWeight(), 5e6 / s.nmpc.horizon);
  EXPECT_TRUE(s.uav.hard_limits);
}

TEST(Scenario, YamlRoundTripReproducesEveryKey) {
  Scenario s;
  s.nmpc.horizon = 7;
  s.radar.sigma_r_m = {1.5, 2.5, 3.5};
  s.lvfg.exact_heading_rate = true;
  s.nmpc.solver = guidance::NmpcSolver::Paper;
  const std::string path = writeTemp("roundtrip.yaml", scenarioToYaml(s));
  const Scenario back = loadScenario(path);
  EXPECT_EQ(scenarioToYaml(back), scenarioToYaml(s));
}

TEST(Scenario, EveryKeyWrittenToScenarioYamlReadsBackAsTheSameValue) {
  // A value other than the default for every key; a key missing here fails the test.
  const std::map<std::string, std::string> changed = {
      {"name", "every key"},
      {"control.Ts", "0.4"},
      {"control.sumo_step_s", "0.2"},
      {"control.warmup_s", "30"},
      {"target_model.alpha", "0.5"},
      {"target_model.sigma_a", "0.7"},
      {"radar.sigma_r_m", "[1, 2, 3]"},
      {"radar.sigma_phi_deg", "[4]"},
      {"radar.max_range_m", "900"},
      {"radar.detection_probability", "0.9"},
      {"radar.occlusion", "true"},
      {"radar.building_height_m", "12"},
      {"ekf.init_velocity_sigma_mps", "11"},
      {"ekf.init_acceleration_sigma_mps2", "3"},
      {"ekf.gate_probability", "0.99"},
      {"fusion.enabled", "false"},
      {"tracking.model", "singer"},
      {"tracking.prediction", "singer"},
      {"tracking.signals", "false"},
      {"uav.count", "3"},
      {"uav.v0", "35"},
      {"uav.vmax", "9"},
      {"uav.wmax", "0.25"},
      {"uav.tau_v", "0.5"},
      {"uav.tau_w", "0.25"},
      {"uav.hard_limits", "false"},
      {"uav.truth_substeps", "12"},
      {"uav.altitude_m", "80"},
      {"wind.speed_mps", "8"},
      {"wind.from_deg", "270"},
      {"wind.turbulence", "moderate"},
      {"wind.compensation", "false"},
      {"wind.estimate_tau_s", "20"},
      {"wind.phase_relief", "false"},
      {"tracking.fold_back_m", "25"},
      {"tracking.route_turns", "0.3"},
      {"tracking.route_history", "false"},
      {"tracking.exit_free_flow", "0.2"},
      {"tracking.prediction_lanes", "2"},
      {"tracking.learn_speed_factor", "false"},
      {"tracking.junction_approach", "false"},
      {"standoff.rd", "450"},
      {"standoff.rc", "25"},
      {"nmpc.horizon", "8"},
      {"nmpc.solver", "scaled_gradient"},
      {"nmpc.prediction", "euler"},
      {"nmpc.phase_term", "paper"},
      {"nmpc.orbit_restart", "false"},
      {"nmpc.terminal_cost", "none"},
      {"nmpc.pt", "1e5"},
      {"nmpc.pr", "1e5"},
      {"nmpc.pd", "4e6"},
      {"nmpc.qr", "3"},
      {"nmpc.qd", "4"},
      {"nmpc.rv", "90"},
      {"nmpc.rw", "40"},
      {"nmpc.mu_v", "900"},
      {"nmpc.mu_w", "800"},
      {"nmpc.mu_c", "700"},
      {"nmpc.max_iterations", "40"},
      {"nmpc.tolerance", "1e-8"},
      {"nmpc.initial_step", "0.2"},
      {"nmpc.step_shrink", "0.7"},
      {"lvfg.kv", "0.1"},
      {"lvfg.kw", "1.5"},
      {"lvfg.exact_heading_rate", "true"},
      {"lvfg.heading_for_speed", "false"},
      {"link.delay_steps", "1"},
      {"link.loss_probability", "0.1"},
      {"link.burst_length", "2"},
      {"link.timeout_steps", "7"},
      {"fault.uav", "1"},
      {"fault.at_s", "100"},
      {"placement.min_range_factor", "1.5"},
      {"placement.max_range_factor", "2.5"},
      {"placement.min_phase_gap_deg", "50"},
      {"traffic.period_s", "3"},
      {"traffic.warmup_s", "100"},
      {"traffic.target_min_route_m", "1500"},
      {"traffic.target_continuous", "false"},
      {"traffic.time_to_teleport_s", "200"},
  };
  const std::vector<std::string> keys = scenarioKeys();
  EXPECT_EQ(changed.size(), keys.size());
  Scenario s;
  const std::map<std::string, std::string> defaults = valuesOf(s);
  for (const std::string& key : keys) {
    ASSERT_EQ(changed.count(key), 1u) << key << " has no value in this test";
    applyOverride(s, key + "=" + changed.at(key));
  }
  const std::map<std::string, std::string> set = valuesOf(s);
  for (const std::string& key : keys) EXPECT_NE(set.at(key), defaults.at(key)) << key;
  EXPECT_NO_THROW(validateScenario(s));

  const Scenario back = loadScenario(writeTemp("every_key.yaml", scenarioToYaml(s)));
  EXPECT_EQ(valuesOf(back), set);
  // The same, field by field for a few of each kind.
  EXPECT_EQ(back.nmpc.solver, guidance::NmpcSolver::ScaledGradient);
  EXPECT_EQ(back.nmpc.prediction, guidance::Prediction::Euler);
  EXPECT_EQ(back.radar.sigma_r_m, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(back.uav.count, 3);
  EXPECT_DOUBLE_EQ(back.control.Ts, 0.4);
  EXPECT_FALSE(back.tracker.signals);
  EXPECT_FALSE(back.fusion.enabled);
  EXPECT_EQ(back.name, "every key");
}

TEST(Scenario, UnknownEnumNameIsRefusedNamingTheKeyAndTheChoices) {
  struct Case {
    const char* set;
    const char* key;
    const char* choices;
  };
  for (const Case& c : {Case{"nmpc.prediction=eulr", "nmpc.prediction", "euler, exact_lag"},
                        Case{"nmpc.solver=ipopt", "nmpc.solver", "paper, scaled_gradient, lm"},
                        Case{"nmpc.phase_term=angle", "nmpc.phase_term", "paper, angular"},
                        Case{"nmpc.solver=", "nmpc.solver", "paper, scaled_gradient, lm"}}) {
    Scenario s;
    const std::string msg = errorOf([&] { applyOverride(s, c.set); });
    EXPECT_NE(msg.find(c.key), std::string::npos) << c.set << " -> " << msg;
    EXPECT_NE(msg.find(c.choices), std::string::npos) << c.set << " -> " << msg;
  }
  const std::string path = writeTemp("bad_enum.yaml", "nmpc:\n  prediction: eulr\n");
  const std::string msg = errorOf([&] { loadScenario(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("nmpc.prediction"), std::string::npos) << msg;
  EXPECT_NE(msg.find("euler, exact_lag"), std::string::npos) << msg;
}

TEST(Scenario, EveryEnumNameIsAcceptedAndReadsBackAsItself) {
  Scenario s;
  for (const auto& n : guidance::kNmpcSolverNames) {
    applyOverride(s, std::string("nmpc.solver=") + n.name);
    EXPECT_EQ(s.nmpc.solver, n.value) << n.name;
    EXPECT_STREQ(guidance::toString(s.nmpc.solver), n.name);
  }
  for (const auto& n : guidance::kPredictionNames) {
    applyOverride(s, std::string("nmpc.prediction=") + n.name);
    EXPECT_EQ(s.nmpc.prediction, n.value) << n.name;
    EXPECT_STREQ(guidance::toString(s.nmpc.prediction), n.name);
  }
  for (const auto& n : guidance::kPhaseTermNames) {
    applyOverride(s, std::string("nmpc.phase_term=") + n.name);
    EXPECT_EQ(s.nmpc.phase_term, n.value) << n.name;
    EXPECT_STREQ(guidance::toString(s.nmpc.phase_term), n.name);
  }
  applyOverride(s, "nmpc.solver='lm'");  // quoted, as in a file
  EXPECT_EQ(s.nmpc.solver, guidance::NmpcSolver::LevenbergMarquardt);
}

TEST(Scenario, ScaledGradientSolverCanBeChosenAndReachesTheNmpc) {
  Scenario s;
  applyOverride(s, "nmpc.solver=scaled_gradient");
  EXPECT_NO_THROW(validateScenario(s));
  EXPECT_EQ(agentConfig(s, Law::Nmpc, 0).nmpc.solver, guidance::NmpcSolver::ScaledGradient);
  applyOverride(s, "nmpc.solver=paper");
  EXPECT_EQ(agentConfig(s, Law::Nmpc, 1).nmpc.solver, guidance::NmpcSolver::Paper);
  applyOverride(s, "nmpc.prediction=euler");
  applyOverride(s, "nmpc.phase_term=paper");
  const AgentConfig c = agentConfig(s, Law::Nmpc, 0);
  EXPECT_EQ(c.nmpc.prediction, guidance::Prediction::Euler);
  EXPECT_EQ(c.nmpc.phase_term, guidance::PhaseTerm::Paper);
}

TEST(Scenario, ControlPeriodReachesEveryModuleFromTheOneKey) {
  Scenario s;
  applyOverride(s, "control.sumo_step_s=0.2");
  applyOverride(s, "control.Ts=0.4");
  ASSERT_NO_THROW(validateScenario(s));
  const AgentConfig c = agentConfig(s, Law::Nmpc, 0);
  EXPECT_DOUBLE_EQ(c.Ts(), 0.4);
  EXPECT_DOUBLE_EQ(c.ekf.Ts, 0.4);
  EXPECT_DOUBLE_EQ(c.nmpc.ts, 0.4);
  EXPECT_DOUBLE_EQ(metricsOptions(s).Ts, 0.4);
}

TEST(Scenario, HorizonHasOneLimitInTheScenarioAndTheNmpc) {
  Scenario s;
  s.nmpc.horizon = guidance::kMaxHorizon;
  EXPECT_NO_THROW(validateScenario(s));
  EXPECT_EQ(agentConfig(s, Law::Nmpc, 0).nmpc.validate(), "");
  s.nmpc.horizon = guidance::kMaxHorizon + 1;
  EXPECT_NE(errorOf([&] { validateScenario(s); }).find("nmpc.horizon"), std::string::npos);
  EXPECT_EQ(agentConfig(s, Law::Nmpc, 0).nmpc.validate().rfind("horizon", 0), 0u);
}

TEST(Scenario, EveryKeyIsListedOnceWithItsDefaultRangeAndDoc) {
  const std::vector<ScenarioKeyInfo> info = scenarioKeyInfo();
  std::set<std::string> names;
  for (const ScenarioKeyInfo& k : info) {
    EXPECT_TRUE(names.insert(k.name).second) << k.name << " is listed twice";
    EXPECT_FALSE(k.default_value.empty()) << k.name;
    EXPECT_FALSE(k.accepted.empty()) << k.name;
    EXPECT_FALSE(k.doc.empty()) << k.name << " has no doc";
  }
  const std::string table = scenarioKeyTable();
  EXPECT_NE(table.find("| `nmpc.horizon` | 16 | [1, 64] | N |"), std::string::npos) << table;
  EXPECT_NE(table.find("| `nmpc.solver` | riccati | one of: paper, scaled_gradient, lm, riccati |"),
            std::string::npos)
      << table;
  // A '|' in a doc is escaped, or it would split the Markdown cell.
  EXPECT_NE(table.find("\\|u_v - v0\\| limit"), std::string::npos) << table;
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), static_cast<long>(info.size()) + 2);
}

TEST(Scenario, UnknownKeyInFileIsNamed) {
  const std::string path = writeTemp("unknown.yaml", "nmpc:\n  horizn: 4\n");
  const std::string msg = errorOf([&] { loadScenario(path); });
  EXPECT_NE(msg.find("nmpc.horizn"), std::string::npos) << msg;
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
}

TEST(Scenario, InvalidYamlNamesTheFile) {
  const std::string path = writeTemp("invalid.yaml", "nmpc: [1, 2\n");
  const std::string msg = errorOf([&] { loadScenario(path); });
  EXPECT_NE(msg.find("invalid YAML"), std::string::npos) << msg;
}

TEST(Scenario, MissingFileIsAnError) {
  EXPECT_NE(errorOf([] { loadScenario("/nonexistent/standoff.yaml"); }).find("cannot open"),
            std::string::npos);
}

TEST(Scenario, SetOverridesOneKey) {
  Scenario s;
  applyOverride(s, "nmpc.horizon=16");
  applyOverride(s, "radar.sigma_phi_deg=1,2");
  EXPECT_EQ(s.nmpc.horizon, 16);
  ASSERT_EQ(s.radar.sigma_phi_deg.size(), 2u);
  EXPECT_DOUBLE_EQ(s.radar.sigma_phi_deg[1], 2.0);
}

TEST(Scenario, SetRejectsUnknownKeyMalformedAndNonNumeric) {
  Scenario s;
  EXPECT_NE(errorOf([&] { applyOverride(s, "nmpc.nope=1"); }).find("nmpc.nope"), std::string::npos);
  EXPECT_NE(errorOf([&] { applyOverride(s, "nmpc.horizon"); }).find("KEY=VALUE"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { applyOverride(s, "standoff.rd=abc"); }).find("standoff.rd"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { applyOverride(s, "nmpc.horizon=2.5"); }).find("integer"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { applyOverride(s, "uav.hard_limits=maybe"); }).find("true or false"),
            std::string::npos);
}

TEST(Scenario, OutOfRangeValuesNameTheKey) {
  struct Case {
    const char* set;
    const char* key;
  };
  for (const Case& c :
       {Case{"nmpc.horizon=0", "nmpc.horizon"}, Case{"standoff.rd=0", "standoff.rd"},
        Case{"control.Ts=-1", "control.Ts"}, Case{"radar.sigma_r_m=-5", "radar.sigma_r_m"},
        Case{"radar.sigma_phi_deg=1,-2", "radar.sigma_phi_deg"},
        Case{"link.loss_probability=1.5", "link.loss_probability"},
        Case{"uav.count=1", "uav.count"}}) {
    Scenario s;
    applyOverride(s, c.set);
    const std::string msg = errorOf([&] { validateScenario(s); });
    EXPECT_NE(msg.find(c.key), std::string::npos) << c.set << " -> " << msg;
  }
}

TEST(Scenario, FaultAndLinkKeysAreSetAndChecked) {
  Scenario s;
  EXPECT_EQ(s.fault.uav, -1);
  applyOverride(s, "fault.uav=1");
  applyOverride(s, "fault.at_s=150");
  applyOverride(s, "link.burst_length=3");
  applyOverride(s, "link.timeout_steps=8");
  EXPECT_EQ(s.fault.uav, 1);
  EXPECT_DOUBLE_EQ(s.fault.at_s, 150);
  EXPECT_NO_THROW(validateScenario(s));
  s.fault.uav = 2;  // a team of two has slots 0 and 1
  EXPECT_NE(errorOf([&] { validateScenario(s); }).find("fault.uav"), std::string::npos);
  s.uav.count = 3;
  EXPECT_NO_THROW(validateScenario(s));
  s.fault.uav = -2;
  EXPECT_NE(errorOf([&] { validateScenario(s); }).find("fault.uav"), std::string::npos);
  s.fault.uav = 0;
  s.fault.at_s = -1;
  EXPECT_NE(errorOf([&] { validateScenario(s); }).find("fault.at_s"), std::string::npos);
}

TEST(Scenario, TimeoutMustExceedTheDelay) {
  Scenario s;
  s.link.delay_steps = 6;
  s.link.timeout_steps = 6;
  EXPECT_NE(errorOf([&] { validateScenario(s); }).find("link.timeout_steps"), std::string::npos);
  s.link.timeout_steps = 7;
  EXPECT_NO_THROW(validateScenario(s));
}

TEST(Scenario, BurstLengthMustBeReachable) {
  Scenario s;
  s.link.loss_probability = 0.5;
  s.link.burst_length = 0.5;  // a burst lasts at least one step
  EXPECT_NE(errorOf([&] { validateScenario(s); }).find("link.burst_length"), std::string::npos);
  s.link.burst_length = 0.9 / 0.1;  // L / (L + 1) = 0.9: fine
  EXPECT_NO_THROW(validateScenario(s));
  s.link.loss_probability = 0.95;
  EXPECT_NE(errorOf([&] { validateScenario(s); }).find("link.burst_length"), std::string::npos);
}

TEST(Scenario, ControlPeriodMustBeWholeSumoSteps) {
  Scenario s;
  s.control.Ts = 0.55;
  s.control.sumo_step_s = 0.1;
  EXPECT_NE(errorOf([&] { validateScenario(s); }).find("control.Ts"), std::string::npos);
}

TEST(Scenario, ShippedScenarioFilesLoadAndValidate) {
  for (const char* name : {"default.yaml", "paper.yaml"}) {
    const Scenario s = loadScenario(std::string(STANDOFF_SOURCE_DIR) + "/config/" + name);
    EXPECT_NO_THROW(validateScenario(s)) << name;
  }
  const Scenario paper = loadScenario(std::string(STANDOFF_SOURCE_DIR) + "/config/paper.yaml");
  EXPECT_EQ(paper.nmpc.horizon, 4);
  EXPECT_FALSE(paper.uav.hard_limits);
  EXPECT_FALSE(paper.lvfg.heading_for_speed);  // eq. 64 as printed
  EXPECT_EQ(paper.nmpc.solver, guidance::NmpcSolver::Paper);
  EXPECT_DOUBLE_EQ(paper.nmpc.pr, 2e5);                     // Table 1
  EXPECT_DOUBLE_EQ(paper.nmpc.stageStandoffWeight(), 5e4);  // pr / N, Table 1
  EXPECT_EQ(paper.nmpc.terminal_cost, guidance::TerminalCost::None);
  EXPECT_DOUBLE_EQ(paper.nmpc.stagePhaseWeight(), 1.25e6);
}

TEST(Scenario, ShippedDefaultFileEqualsBuiltInDefaults) {
  const Scenario s = loadScenario(std::string(STANDOFF_SOURCE_DIR) + "/config/default.yaml");
  EXPECT_EQ(scenarioToYaml(s), scenarioToYaml(Scenario{}));
}

TEST(Scenario, SumoStepMustBeAWholeNumberOfMilliseconds) {
  // SUMO 1.15 rounds its step to whole ms: 0.0005 s would run at another rate than ours.
  Scenario s;
  s.control.sumo_step_s = 0.0005;
  s.control.Ts = 0.5;
  EXPECT_NE(errorOf([&] { validateScenario(s); }).find("control.sumo_step_s"), std::string::npos);
  s.control.sumo_step_s = 0.0015;
  s.control.Ts = 0.003;
  EXPECT_NE(errorOf([&] { validateScenario(s); }).find("control.sumo_step_s"), std::string::npos);
  s.control.sumo_step_s = 0.001;
  s.control.Ts = 0.5;
  EXPECT_NO_THROW(validateScenario(s));
  s.control.sumo_step_s = 0.025;
  s.control.Ts = 0.1;
  EXPECT_NO_THROW(validateScenario(s));
}

TEST(Scenario, TrafficTimesAreBounded) {
  // SUMO steps through the whole warm-up; the teleport time goes to SUMO as an int.
  for (const char* set : {"traffic.warmup_s=1e15", "traffic.time_to_teleport_s=1e300",
                          "traffic.target_min_route_m=1e300"}) {
    Scenario s;
    applyOverride(s, set);
    const std::string key = std::string(set).substr(0, std::string(set).find('='));
    EXPECT_NE(errorOf([&] { validateScenario(s); }).find(key), std::string::npos) << set;
  }
}

TEST(Scenario, GateProbabilityOfOneIsRefused) {
  Scenario s;
  s.ekf.gate_probability = 1;  // an infinite chi-square gate
  const std::string msg = errorOf([&] { validateScenario(s); });
  EXPECT_NE(msg.find("ekf.gate_probability"), std::string::npos) << msg;
  EXPECT_NE(msg.find("1)"), std::string::npos) << msg;  // the range is shown open at 1
  s.ekf.gate_probability = 0.9999;
  EXPECT_NO_THROW(validateScenario(s));
}

TEST(Scenario, SpeedLimitMustBeBelowTheNominalSpeed) {
  Scenario s;
  s.uav.vmax = s.uav.v0;
  EXPECT_NE(errorOf([&] { validateScenario(s); }).find("uav.vmax"), std::string::npos);
  s.uav.vmax = s.uav.v0 + 5;
  EXPECT_NE(errorOf([&] { validateScenario(s); }).find("uav.vmax"), std::string::npos);
  s.uav.vmax = s.uav.v0 - 1;
  EXPECT_NO_THROW(validateScenario(s));
}

TEST(Scenario, LagsTooShortForTheTruthIntegrationAreRefused) {
  Scenario s;
  s.uav.tau_v = 1e-4;  // h / tau = 0.05 / 1e-4 = 500: RK4 diverges
  EXPECT_NE(errorOf([&] { validateScenario(s); }).find("uav.tau_v"), std::string::npos);
  s = Scenario{};
  s.uav.tau_w = 0.02;  // h = 0.05: h / tau = 2.5 > 2
  EXPECT_NE(errorOf([&] { validateScenario(s); }).find("uav.tau_w"), std::string::npos);
  s.uav.truth_substeps = 20;  // h = 0.025: h / tau = 1.25, stable
  EXPECT_NO_THROW(validateScenario(s));
}

TEST(Scenario, SetTakesYamlFlowValuesLikeAFile) {
  for (const char* list : {"[3,4]", "[3, 4]", "3,4", " [3 , 4] "}) {
    Scenario s;
    applyOverride(s, std::string("radar.sigma_r_m=") + list);
    EXPECT_EQ(s.radar.sigma_r_m, (std::vector<double>{3, 4})) << list;
  }
  Scenario s;
  applyOverride(s, "radar.sigma_r_m=[7]");
  EXPECT_EQ(s.radar.sigma_r_m, std::vector<double>{7});
  applyOverride(s, "uav.hard_limits=false");
  EXPECT_FALSE(s.uav.hard_limits);
  applyOverride(s, "uav.hard_limits=true");
  EXPECT_TRUE(s.uav.hard_limits);
  applyOverride(s, "name=\"quoted: # name\"");
  EXPECT_EQ(s.name, "quoted: # name");
  applyOverride(s, "name='single'");
  EXPECT_EQ(s.name, "single");
  applyOverride(s, "name=a\"b\\c");  // unquoted free text stays verbatim
  EXPECT_EQ(s.name, "a\"b\\c");
  applyOverride(s, "name=run #3: fast");
  EXPECT_EQ(s.name, "run #3: fast");
  EXPECT_NE(errorOf([&] { applyOverride(s, "standoff.rd=[1,2]"); }).find("not a list"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { applyOverride(s, "radar.sigma_r_m=[3,x]"); }).find("radar.sigma_r_m"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { applyOverride(s, "radar.sigma_r_m=[3,4"); }).find("radar.sigma_r_m"),
            std::string::npos);
}

TEST(Scenario, SetAndFileReadTheSameValueTheSameWay) {
  for (const char* value : {"[3, 4]", "3,4", "[5]"}) {
    Scenario by_set;
    applyOverride(by_set, std::string("radar.sigma_r_m=") + value);
    const Scenario by_file =
        loadScenario(writeTemp("list.yaml", std::string("radar:\n  sigma_r_m: ") + value + "\n"));
    EXPECT_EQ(by_set.radar.sigma_r_m, by_file.radar.sigma_r_m) << value;
  }
}

TEST(Scenario, AwkwardNamesRoundTripThroughScenarioYaml) {
  for (const std::string name : {"a\"b\\c",
                                 "it's",
                                 "key: value",
                                 "# not a comment",
                                 "  leading and trailing  ",
                                 "line one\nline two",
                                 "tab\there",
                                 "unicode: \xc3\xa9t\xc3\xa9 \xe2\x86\x92 \xe6\x97\xa5",
                                 "",
                                 "null",
                                 "true",
                                 "~",
                                 "[1, 2]",
                                 "{a: b}",
                                 "&anchor",
                                 "*alias",
                                 "!tag",
                                 "- dash",
                                 "%percent",
                                 "@at",
                                 "`tick`",
                                 "1e3",
                                 "---",
                                 "..."}) {
    Scenario s;
    s.name = name;
    const Scenario back = loadScenario(writeTemp("awkward.yaml", scenarioToYaml(s)));
    EXPECT_EQ(back.name, name);
    EXPECT_EQ(scenarioToYaml(back), scenarioToYaml(s)) << name;
  }
}

TEST(Scenario, NameMustBeUtf8ForSummaryJson) {
  Scenario s;
  for (const char* bad : {"a\xff", "\xc3", "\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80"}) {
    s.name = bad;
    EXPECT_NE(errorOf([&] { validateScenario(s); }).find("'name'"), std::string::npos) << bad;
  }
  for (const char* good : {"", "plain", "\xc3\xa9t\xc3\xa9", "\xe6\x97\xa5", "\xf0\x9f\x9a\x81"}) {
    s.name = good;
    EXPECT_NO_THROW(validateScenario(s)) << good;
  }
}

TEST(Scenario, ConfigThatIsNotARegularFileIsRefusedWithoutOpening) {
  const std::string dir = testing::TempDir() + "scenario_dir";
  std::filesystem::create_directories(dir);
  EXPECT_NE(errorOf([&] { loadScenario(dir); }).find("not a regular file"), std::string::npos);
  const std::string fifo = testing::TempDir() + "scenario.fifo";
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Would block forever in the read if the FIFO were opened.
  EXPECT_NE(errorOf([&] { loadScenario(fifo); }).find("not a regular file"), std::string::npos);
  std::filesystem::remove(fifo);
}

}  // namespace
}  // namespace standoff::cosim
