// Replay of a recorded target trajectory CSV: `t,x,y` in metres, optional `speed,heading`
// (heading in radians from the x axis, counter-clockwise). Positions are interpolated linearly
// between samples; without speed/heading the velocity is the slope of the segment.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "cosim/traffic_source.h"

namespace standoff::cosim {
namespace {

struct Sample {
  double t, x, y, speed, heading;
};

// Beyond these, doubles lose what the chase needs: at |t| = 1e9 s a double still resolves 0.1 us
// (far below SUMO's 1 ms), at 1e17 s adding Ts = 0.5 changes nothing and the replay would never
// advance; at |x| = 1e7 m positions still resolve ~2 nm, but squared ranges (~1e14 m^2) and the
// EKF's covariances would start to lose all their digits.
constexpr double kMaxAbsTime_s = 1e9;
constexpr double kMaxAbsCoordinate_m = 1e7;

bool parseNumber(const std::string& text, double& out) {
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size();
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  return cells;
}

std::vector<Sample> readTrajectory(const std::string& path, bool& has_kinematics) {
  std::ifstream in(path);
  if (!in) throw TrafficInputError(path + ": cannot open trajectory file");
  std::vector<Sample> samples;
  std::string line;
  int line_no = 0;
  int columns = -1;
  has_kinematics = false;
  while (std::getline(in, line)) {
    ++line_no;
    // A UTF-8 byte-order mark, as spreadsheet programs write: not part of the header's "t".
    if (line_no == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> cells = splitCsv(line);
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    double first;
    if (samples.empty() && columns < 0 && !parseNumber(cells[0], first)) {
      // A header row: learn the columns it names.
      if (cells.size() < 3 || cells[0] != "t" || cells[1] != "x" || cells[2] != "y")
        throw TrafficInputError(where + "header must start with t,x,y");
      columns = static_cast<int>(cells.size());
      has_kinematics = columns >= 5 && cells[3] == "speed" && cells[4] == "heading";
      continue;
    }
    if (columns < 0) {
      columns = static_cast<int>(cells.size());
      has_kinematics = columns >= 5;
    }
    if (cells.size() < 3) throw TrafficInputError(where + "expected at least t,x,y");
    double v[5] = {0, 0, 0, 0, 0};
    const size_t n = has_kinematics ? 5 : 3;
    if (cells.size() < n) throw TrafficInputError(where + "expected t,x,y,speed,heading");
    for (size_t i = 0; i < n; ++i) {
      if (!parseNumber(cells[i], v[i]))
        throw TrafficInputError(where + "'" + cells[i] + "' is not a number");
      if (!std::isfinite(v[i])) throw TrafficInputError(where + "value is NaN or infinite");
    }
    if (std::fabs(v[0]) > kMaxAbsTime_s)
      throw TrafficInputError(where + "time " + cells[0] + " is beyond +-1e9 s (shift the clock)");
    if (std::fabs(v[1]) > kMaxAbsCoordinate_m || std::fabs(v[2]) > kMaxAbsCoordinate_m)
      throw TrafficInputError(where + "position beyond +-1e7 m (use local coordinates)");
    if (!samples.empty() && v[0] <= samples.back().t)
      throw TrafficInputError(where + "time must increase strictly (t = " + cells[0] + ")");
    samples.push_back({v[0], v[1], v[2], v[3], v[4]});
  }
  if (samples.size() < 2)
    throw TrafficInputError(path + ": a trajectory needs at least two samples");
  return samples;
}

class TrajectorySource : public TrafficSource {
 public:
  explicit TrajectorySource(std::string path) : path_(std::move(path)) {
    samples_ = readTrajectory(path_, has_kinematics_);
  }

  void start() override {
    t_ = origin_t_ = samples_.front().t;
    steps_ = 0;
    evaluate();
  }

  const TargetTruth& advance(double dt) override {
    if (end_ != DriveEnd::Running) return truth_;
    const Eigen::Vector2d before = truth_.position;
    // Step index times dt from the start, not t += dt: the clock cannot drift or stall.
    if (dt != step_dt_) {
      origin_t_ = t_;
      step_dt_ = dt;
      steps_ = 0;
    }
    ++steps_;
    t_ = origin_t_ + static_cast<double>(steps_) * dt;
    if (t_ > samples_.back().t + 1e-9) {
      end_ = DriveEnd::Arrived;
      return truth_;
    }
    evaluate();
    odometer_m_ += (truth_.position - before).norm();
    return truth_;
  }

  const TargetTruth& current() const override { return truth_; }
  DriveEnd driveEnd() const override { return end_; }
  std::string sourceName() const override { return "trajectory"; }
  std::string targetId() const override { return path_; }
  double routeLengthM() const override { return odometer_m_; }

 private:
  void evaluate() {
    while (segment_ + 2 < samples_.size() && samples_[segment_ + 1].t <= t_) ++segment_;
    const Sample& a = samples_[segment_];
    const Sample& b = samples_[segment_ + 1];
    const double w = std::clamp((t_ - a.t) / (b.t - a.t), 0.0, 1.0);
    truth_.t = t_ - samples_.front().t;
    truth_.position = Eigen::Vector2d(a.x + w * (b.x - a.x), a.y + w * (b.y - a.y));
    if (has_kinematics_) {
      truth_.speed_mps = a.speed + w * (b.speed - a.speed);
      const double dh = std::remainder(b.heading - a.heading, 2 * M_PI);
      truth_.heading_rad = std::remainder(a.heading + w * dh, 2 * M_PI);
      truth_.velocity = truth_.speed_mps *
                        Eigen::Vector2d(std::cos(truth_.heading_rad), std::sin(truth_.heading_rad));
    } else {
      truth_.velocity = Eigen::Vector2d(b.x - a.x, b.y - a.y) / (b.t - a.t);
      truth_.speed_mps = truth_.velocity.norm();
      if (truth_.speed_mps > 1e-6)
        truth_.heading_rad = std::atan2(truth_.velocity.y(), truth_.velocity.x());
    }
  }

  std::string path_;
  std::vector<Sample> samples_;
  bool has_kinematics_ = false;
  size_t segment_ = 0;
  double t_ = 0;
  double origin_t_ = 0;  // t_ = origin_t_ + steps_ * step_dt_
  double step_dt_ = 0;
  int64_t steps_ = 0;
  double odometer_m_ = 0;
  TargetTruth truth_;
  DriveEnd end_ = DriveEnd::Running;
};

}  // namespace

std::unique_ptr<TrafficSource> makeTrajectorySource(const std::string& csv_path) {
  return std::make_unique<TrajectorySource>(csv_path);
}

void checkTrajectoryFile(const std::string& csv_path) {
  bool has_kinematics = false;
  readTrajectory(csv_path, has_kinematics);
}

}  // namespace standoff::cosim
