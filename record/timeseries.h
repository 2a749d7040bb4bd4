#pragma once
// The recording format of a run (DIR/timeseries.csv): one row per control step, guidance law and
// UAV. The co-simulator's recorder writes it through this code and the renderer reads it back, so
// both always agree on columns and number formatting. Doubles are written in shortest round-trip
// form, so write -> read gives back the identical bits (live and offline rendering see the same
// numbers).
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

namespace standoff::record {

struct TimeseriesRow {
  // --- contract columns, in contract order ---
  std::string guidance;                 // "nmpc" or "lvfg"
  double t = 0;                         // simulated time, s
  int uav = 0;                          // UAV index, 0-based
  double x = 0, y = 0;                  // UAV position, m
  double psi = 0;                       // UAV heading, rad from the x axis
  double v = 0;                         // UAV airspeed, m/s
  double omega = 0;                     // UAV turn rate, rad/s
  double u_v = 0;                       // commanded speed actually flown, m/s
  double u_omega = 0;                   // commanded turn rate actually flown, rad/s
  double target_x = 0, target_y = 0;    // true target position, m
  double target_vx = 0, target_vy = 0;  // true target velocity, m/s
  double est_x = 0, est_y = 0;          // fused estimate used by this UAV, m
  double est_vx = 0, est_vy = 0;        // m/s
  double range_m = std::numeric_limits<double>::quiet_NaN();  // measured range; NaN = none
  double standoff_error_m = 0;                                // | |p_uav - p_target_true| - r_d |
  double phase_deg = 0;                                       // phase gap to the partner, degrees
  double solve_us = 0;  // guidance computation wall time, microseconds
  int iterations = 0;   // solver iterations (0 for LVFG)
  // --- extra columns (appended after the contract's) ---
  double est_pxx = 0, est_pxy = 0, est_pyy = 0;  // fused position covariance, m^2
  double target_heading = 0;                     // rad from the x axis
  bool measured = false;                         // a radar detection arrived this step
  bool lost = false;                             // this UAV is lost (crashed / out of contact)
  int team_n = 0;  // UAVs this UAV believes alive, itself included (0: lost or not recorded)
  // Age in control steps of the newest message this UAV holds from each slot, in slot order,
  // ';'-separated, '-' for itself (e.g. "-;1;9"); empty when lost or not recorded.
  std::string partner_age_steps;
  // How the guidance computation ended: converged | max_iterations | step_too_small |
  // invalid_problem (LVFG: converged); empty when lost or not recorded.
  std::string solve_status;
  // The UAV's speed over the ground, m/s (the airspeed v plus the wind, as vectors); NaN in a
  // file written before it existed.
  double ground_speed = std::numeric_limits<double>::quiet_NaN();
  double wind_x = 0, wind_y = 0;
  bool blocked = false;  // a building stood in this look's line of sight (radar.occlusion)  // the
                         // true wind at the UAV (steady + gust), m/s
  // --- geo columns: only in runs on geo-referenced networks (TimeseriesLayout::geo) ---
  // WGS84 longitude and latitude in degrees, from the network's projection.
  double lon = std::numeric_limits<double>::quiet_NaN();  // the UAV
  double lat = std::numeric_limits<double>::quiet_NaN();
  double target_lon = std::numeric_limits<double>::quiet_NaN();  // the true target
  double target_lat = std::numeric_limits<double>::quiet_NaN();
  double est_lon = std::numeric_limits<double>::quiet_NaN();  // the fused estimate
  double est_lat = std::numeric_limits<double>::quiet_NaN();
};

// Which optional column groups a file has. The geo columns exist only where the network is
// geo-referenced: a column of NaN everywhere else would read as data.
struct TimeseriesLayout {
  bool geo = false;
};

// The header line, without a trailing newline.
const std::string& timeseriesHeader(TimeseriesLayout layout = {});
void writeTimeseriesHeader(std::ostream& out, TimeseriesLayout layout = {});  // header + '\n'
// One line + '\n'.
void writeTimeseriesRow(std::ostream& out, const TimeseriesRow& row, TimeseriesLayout layout = {});
// One line, no newline.
std::string formatTimeseriesRow(const TimeseriesRow& row, TimeseriesLayout layout = {});

// Shortest text that parses back to exactly `value` ("nan", "inf", "-inf" for non-finite).
std::string formatShortest(double value);

// Reads a whole file. Columns are matched by header name: every contract column must be present,
// the extra columns are optional (defaults above) and unknown columns are ignored. Throws
// std::runtime_error("path:line: what is wrong") on a missing file or malformed content.
std::vector<TimeseriesRow> readTimeseries(const std::string& path);
// The same from a stream; `source_name` is used in error messages.
std::vector<TimeseriesRow> readTimeseries(std::istream& in, const std::string& source_name);

// Rows as the CSV would give them back (format, then parse): lets a live consumer see the identical
// doubles an offline reader of the recording sees.
TimeseriesRow roundTripThroughText(const TimeseriesRow& row);
std::vector<TimeseriesRow> roundTripThroughText(const std::vector<TimeseriesRow>& rows);

}  // namespace standoff::record
