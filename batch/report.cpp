#include "batch/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "batch/statistics.h"

namespace standoff::batch {
namespace {

constexpr double kConfidence = 0.95;
constexpr const char* kLaws[] = {"nmpc", "lvfg"};

nlohmann::json intervalJson(const MeanInterval& m) {
  nlohmann::json j;
  j["n"] = m.n;
  j["mean"] = m.n > 0 ? nlohmann::json(m.mean) : nlohmann::json();
  j["stddev"] = m.n > 1 ? nlohmann::json(m.stddev) : nlohmann::json();
  j["ci95_low"] = m.lower ? nlohmann::json(*m.lower) : nlohmann::json();
  j["ci95_high"] = m.upper ? nlohmann::json(*m.upper) : nlohmann::json();
  return j;
}

bool isOk(const nlohmann::json& record) { return record.value("status", "") == "ok"; }

// The metric of one law in one run, when that law ran and produced a finite number. A dotted
// name is a path into the law's object: "prediction_rmse_m.2" is prediction_rmse_m's "2".
bool metricValue(const nlohmann::json& record, const char* law, const char* metric, double& out) {
  if (!isOk(record)) return false;
  const auto guidance = record.find("guidance");
  if (guidance == record.end() || !guidance->is_object()) return false;
  const auto law_it = guidance->find(law);
  if (law_it == guidance->end() || !law_it->is_object()) return false;
  const nlohmann::json* value = &*law_it;
  const std::string path = metric;
  for (size_t begin = 0; begin <= path.size();) {
    const size_t dot = std::min(path.find('.', begin), path.size());
    const auto child = value->find(path.substr(begin, dot - begin));
    if (!value->is_object() || child == value->end()) return false;
    value = &*child;
    begin = dot + 1;
  }
  if (!value->is_number()) return false;
  out = value->get<double>();
  return std::isfinite(out);
}

nlohmann::json metricReport(const std::vector<nlohmann::json>& records, const MetricSpec& spec) {
  nlohmann::json j;
  j["better"] = betterText(spec);
  j["wall_clock"] = spec.wall_clock;
  for (const char* law : kLaws) {
    std::vector<double> values;
    double v;
    for (const auto& r : records)
      if (metricValue(r, law, spec.name, v)) values.push_back(v);
    j[law] = intervalJson(meanWithInterval(values, kConfidence));
  }
  std::vector<double> nmpc, lvfg;
  int nmpc_wins = 0, lvfg_wins = 0, ties = 0;
  for (const auto& r : records) {
    double a, b;
    if (!metricValue(r, "nmpc", spec.name, a) || !metricValue(r, "lvfg", spec.name, b)) continue;
    nmpc.push_back(a);
    lvfg.push_back(b);
    // > 0: NMPC better
    const double advantage = spec.ideal ? std::fabs(b - *spec.ideal) - std::fabs(a - *spec.ideal)
                             : spec.higher_is_better ? a - b
                                                     : b - a;
    if (advantage > 0)
      ++nmpc_wins;
    else if (advantage < 0)
      ++lvfg_wins;
    else
      ++ties;
  }
  j["nmpc_minus_lvfg"] = intervalJson(pairedDifference(nmpc, lvfg, kConfidence));
  j["wins"] = {{"nmpc", nmpc_wins}, {"lvfg", lvfg_wins}, {"tie", ties}};
  return j;
}

}  // namespace

std::string betterText(const MetricSpec& spec) {
  if (spec.ideal) {
    char text[48];
    std::snprintf(text, sizeof text, "closer to %g", *spec.ideal);
    return text;
  }
  return spec.higher_is_better ? "higher" : "lower";
}

const std::vector<MetricSpec>& reportMetrics() {
  static const std::vector<MetricSpec> metrics = {
      {"mean_standoff_error_m", false, false}, {"rms_standoff_error_m", false, false},
      {"max_standoff_error_m", false, false},  {"p99_standoff_error_m", false, false},
      {"mean_phase_error_deg", false, false},  {"uv_consumption", false, false},
      {"uw_consumption", false, false},        {"min_separation_m", true, false},
      {"target_rmse_m", false, false},         {"target_nees", false, false, 2.0},
      {"prediction_rmse_m.2", false, false},   {"prediction_rmse_m.4", false, false},
      {"prediction_rmse_m.8", false, false},   {"limit_violation_frac", false, false},
      {"nonconverged_frac", false, false},     {"measured_frac", true, false},
      {"blocked_frac", false, false},          {"solve_us_mean", false, true},
      {"solve_us_p99", false, true},
  };
  return metrics;
}

nlohmann::json buildReport(const std::vector<nlohmann::json>& unsorted,
                           const std::vector<int>& expected_runs) {
  // Summing in run order makes the floating-point results independent of completion order.
  std::vector<nlohmann::json> records = unsorted;
  std::stable_sort(records.begin(), records.end(), [](const auto& a, const auto& b) {
    return a["run"].template get<int>() < b["run"].template get<int>();
  });
  nlohmann::json report;
  report["schema"] = kBatchReportSchema;
  report["confidence"] = kConfidence;

  std::map<int, bool> recorded;
  nlohmann::json failed = nlohmann::json::array();
  int ok = 0;
  for (const auto& r : records) {
    recorded[r["run"].get<int>()] = true;
    if (isOk(r)) {
      ++ok;
    } else {
      failed.push_back({{"run", r["run"]},
                        {"seed", r.value("seed", nlohmann::json())},
                        {"error", r.value("error", std::string("unknown error"))}});
    }
  }
  nlohmann::json missing = nlohmann::json::array();
  std::vector<int> expected = expected_runs;
  std::sort(expected.begin(), expected.end());
  for (int i : expected)
    if (!recorded.count(i)) missing.push_back(i);

  report["runs"] = {{"expected", static_cast<int>(expected.size())},
                    {"recorded", static_cast<int>(records.size())},
                    {"ok", ok},
                    {"failed", static_cast<int>(failed.size())},
                    {"missing", missing},
                    {"failed_runs", failed}};
  nlohmann::json laws = nlohmann::json::object();
  for (const char* law : kLaws) {
    int n = 0;
    for (const auto& r : records)
      if (isOk(r) && r.contains("guidance") && r["guidance"].contains(law)) ++n;
    laws[law] = n;
  }
  report["runs_per_law"] = laws;
  nlohmann::json metrics = nlohmann::json::object();
  for (const MetricSpec& spec : reportMetrics()) metrics[spec.name] = metricReport(records, spec);
  report["metrics"] = metrics;
  return report;
}

nlohmann::json withoutWallClockMetrics(nlohmann::json report) {
  if (report.contains("values")) {  // a sweep report
    for (auto& entry : report["values"]) entry["report"] = withoutWallClockMetrics(entry["report"]);
    return report;
  }
  for (const MetricSpec& spec : reportMetrics())
    if (spec.wall_clock && report.contains("metrics")) report["metrics"].erase(spec.name);
  return report;
}

nlohmann::json buildSweepReport(const std::string& key, const std::vector<SweepEntry>& entries) {
  nlohmann::json j;
  j["schema"] = kSweepReportSchema;
  j["key"] = key;
  nlohmann::json values = nlohmann::json::array();
  for (const SweepEntry& e : entries) values.push_back({{"value", e.value}, {"report", e.report}});
  j["values"] = values;
  return j;
}

std::string reportJsonText(const nlohmann::json& report) {
  return report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace standoff::batch
