#include "cosim/summary_json.h"

namespace standoff::cosim {

nlohmann::json lawJson(const LawMetrics& m) {
  nlohmann::json per_uav = nlohmann::json::array();
  for (size_t i = 0; i < m.per_uav.size(); ++i)
    per_uav.push_back({{"uav", i},
                       {"mean_standoff_error_m", m.per_uav[i].mean_standoff_error_m},
                       {"uv_consumption", m.per_uav[i].uv_consumption},
                       {"uw_consumption", m.per_uav[i].uw_consumption},
                       {"target_rmse_single_m", m.target_rmse_single_m[i]},
                       {"steps", m.per_uav[i].steps}});
  return {{"per_uav", per_uav},
          {"mean_standoff_error_m", m.mean_standoff_error_m},
          {"rms_standoff_error_m", m.rms_standoff_error_m},
          {"mean_phase_error_deg", m.mean_phase_error_deg},
          {"uv_consumption", m.uv_consumption},
          {"uw_consumption", m.uw_consumption},
          {"min_separation_m", m.min_separation_m},
          {"target_rmse_m", m.target_rmse_m},
          {"target_rmse_single_m", m.target_rmse_single_m},
          {"limit_violation_frac", m.limit_violation_frac},
          {"solve_us_mean", m.solve_us_mean},
          {"solve_us_p99", m.solve_us_p99},
          {"steps", m.steps}};
}

namespace {

nlohmann::json optionalJson(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

nlohmann::json windowJson(const ErrorWindow& w) {
  return {{"mean_standoff_error_m", w.mean_standoff_error_m},
          {"mean_phase_error_deg", optionalJson(w.mean_phase_error_deg)},
          {"steps", w.steps}};
}

}  // namespace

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
