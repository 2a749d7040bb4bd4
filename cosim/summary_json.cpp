#include "cosim/summary_json.h"

namespace standoff::cosim {
namespace {

// A metric with nothing to be computed from is null, never 0.
nlohmann::json optionalJson(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

nlohmann::json optionalListJson(const std::vector<std::optional<double>>& values) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& v : values) list.push_back(optionalJson(v));
  return list;
}

// {"2": rmse, "4": rmse, "8": rmse}, keyed by the horizon in whole seconds.
nlohmann::json horizonsJson(const std::array<Metric, kPredictionHorizons>& values) {
  nlohmann::json by_horizon = nlohmann::json::object();
  for (int j = 0; j < kPredictionHorizons; ++j)
    by_horizon[std::to_string(static_cast<int>(kPredictionHorizonsS[j]))] = optionalJson(values[j]);
  return by_horizon;
}

nlohmann::json windowJson(const ErrorWindow& w) {
  return {{"mean_standoff_error_m", optionalJson(w.mean_standoff_error_m)},
          {"mean_phase_error_deg", optionalJson(w.mean_phase_error_deg)},
          {"steps", w.steps}};
}

}  // namespace

nlohmann::json lawJson(const LawMetrics& m) {
  nlohmann::json per_uav = nlohmann::json::array();
  for (size_t i = 0; i < m.per_uav.size(); ++i)
    per_uav.push_back({{"uav", i},
                       {"mean_standoff_error_m", optionalJson(m.per_uav[i].mean_standoff_error_m)},
                       {"uv_consumption", optionalJson(m.per_uav[i].uv_consumption)},
                       {"uw_consumption", optionalJson(m.per_uav[i].uw_consumption)},
                       {"target_rmse_single_m", optionalJson(m.target_rmse_single_m[i])},
                       {"steps", m.per_uav[i].steps}});
  return {{"per_uav", per_uav},
          {"mean_standoff_error_m", optionalJson(m.mean_standoff_error_m)},
          {"rms_standoff_error_m", optionalJson(m.rms_standoff_error_m)},
          {"max_standoff_error_m", optionalJson(m.max_standoff_error_m)},
          {"p99_standoff_error_m", optionalJson(m.p99_standoff_error_m)},
          {"mean_phase_error_deg", optionalJson(m.mean_phase_error_deg)},
          {"uv_consumption", optionalJson(m.uv_consumption)},
          {"uw_consumption", optionalJson(m.uw_consumption)},
          {"min_separation_m", optionalJson(m.min_separation_m)},
          {"target_rmse_m", optionalJson(m.target_rmse_m)},
          {"target_rmse_single_m", optionalListJson(m.target_rmse_single_m)},
          {"prediction_rmse_m", horizonsJson(m.prediction_rmse_m)},
          {"target_nees", optionalJson(m.target_nees)},
          {"limit_violation_frac", optionalJson(m.limit_violation_frac)},
          {"nonconverged_frac", optionalJson(m.nonconverged_frac)},
          {"measured_frac", optionalJson(m.measured_frac)},
          {"blocked_frac", optionalJson(m.blocked_frac)},
          {"solve_us_mean", optionalJson(m.solve_us_mean)},
          {"solve_us_p99", optionalJson(m.solve_us_p99)},
          {"steps", m.steps}};
}

nlohmann::json faultJson(const FaultReport& f, const FaultOptions& o) {
  return {{"uav", f.uav},
          {"at_s", f.at_s},
          {"survivors", f.survivors},
          {"before", windowJson(f.before)},
          {"after", windowJson(f.after)},
          {"detected_s", optionalJson(f.detected_s)},
          {"respace_tolerance_deg", o.respace_tolerance_deg},
          {"respace_hold_s", o.respace_hold_s},
          {"respace_time_s", optionalJson(f.respace_time_s)}};
}

}  // namespace standoff::cosim
