#include "cosim/fcd_observer.h"

#include <cmath>
#include <cstdio>

#include "cosim/team.h"
#include "guidance/uav_model.h"
#include "sumo_net/xml_text.h"

namespace standoff::cosim {
namespace {

// Navigational degrees in [0, 360): 0 = north, clockwise, from radians off the x axis.
double compassDegrees(double heading_rad) {
  double deg = 90.0 - heading_rad * 180.0 / M_PI;
  deg = std::fmod(deg, 360.0);
  return deg < 0 ? deg + 360.0 : deg;
}

}  // namespace

FcdObserver::FcdObserver(std::ostream& out, std::string target_id, double sumo_time_at_start)
    : out_(out), target_id_(sumo_net::xmlEscaped(target_id)), t0_(sumo_time_at_start) {
  out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
          "<fcd-export xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
          "xsi:noNamespaceSchemaLocation=\"http://sumo.dlr.de/xsd/fcd_file.xsd\">\n";
}

void FcdObserver::vehicle(const char* id, const char* type, double x, double y, double heading_rad,
                          double speed_mps) {
  const int n = std::snprintf(line_, sizeof line_,
                              "        <vehicle id=\"%s\" x=\"%.2f\" y=\"%.2f\" angle=\"%.2f\" "
                              "type=\"%s\" speed=\"%.2f\"/>\n",
                              id, x, y, compassDegrees(heading_rad), type, speed_mps);
  if (n > 0) out_.write(line_, std::min<int>(n, sizeof line_ - 1));
}

void FcdObserver::onStep(const ChaseStep& step) {
  const int n =
      std::snprintf(line_, sizeof line_, "    <timestep time=\"%.2f\">\n", t0_ + step.truth.t);
  out_.write(line_, n);
  const TargetTruth& car = step.truth;
  // SUMO's vehicle position is its front bumper.
  const Eigen::Vector2d front =
      car.position +
      0.5 * car.length_m * Eigen::Vector2d(std::cos(car.heading_rad), std::sin(car.heading_rad));
  vehicle(target_id_.c_str(), "target", front.x(), front.y(), car.heading_rad, car.speed_mps);
  char id[64];
  for (const LawStep& law : step.laws) {
    const Team& team = law.team;
    for (int i = 0; i < team.size(); ++i) {
      if (law.samples[i].lost) continue;
      const guidance::UavState& uav = team.agent(i).state();
      std::snprintf(id, sizeof id, "%s.uav%d", team.name().c_str(), i);
      vehicle(id, "uav", uav(guidance::kX), uav(guidance::kY), uav(guidance::kPsi),
              uav(guidance::kV));
    }
  }
  out_ << "    </timestep>\n";
}

void FcdObserver::finish() { out_ << "</fcd-export>\n"; }

}  // namespace standoff::cosim
