#pragma once
// The traffic around the target, for the video.
// DIR/traffic.csv: the other vehicles near the target, one row per control step and vehicle
// within the recorded radius (the target itself is in timeseries.csv), so that the video - live
// or redrawn later by `standoff render` - shows the traffic the car drove in. Header
// t,id,x,y,heading,length_m; x, y the vehicle's centre (SUMO network coordinates, m), heading in
// rad from the x axis. Doubles in shortest round-trip form, as timeseries.csv.
#include <iosfwd>
#include <string>
#include <vector>

namespace standoff::record {

struct TrafficRow {
  double t = 0;  // chase time, s
  std::string id;
  double x = 0, y = 0;  // centre, m
  double heading = 0;   // rad from the x axis
  double length_m = 5;  // SUMO's default passenger car
};

const std::string& trafficHeader();
void writeTrafficHeader(std::ostream& out);                      // header + '\n'
void writeTrafficRow(std::ostream& out, const TrafficRow& row);  // one line + '\n'

// Throws std::runtime_error("path:line: what is wrong") on a missing file or malformed content.
std::vector<TrafficRow> readTraffic(std::istream& in, const std::string& source_name);
std::vector<TrafficRow> readTraffic(const std::string& path);

// DIR/signals.csv: the traffic lights near the target, one row per control step and light:
// header t,tls,state, the state as SUMO spells it (one character per link index: r, y, g, G,
// s, u, o, O), which the network's connections (tl, linkIndex) place on the map.
struct SignalRow {
  double t = 0;
  std::string tls;
  std::string state;
};

// What a control step's record holds of the traffic around the target.
struct StepTraffic {
  std::vector<TrafficRow> vehicles;
  std::vector<SignalRow> signals;
};

const std::string& signalsHeader();
void writeSignalsHeader(std::ostream& out);
void writeSignalRow(std::ostream& out, const SignalRow& row);
std::vector<SignalRow> readSignals(std::istream& in, const std::string& source_name);
std::vector<SignalRow> readSignals(const std::string& path);

}  // namespace standoff::record
