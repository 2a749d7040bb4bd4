// Filters a straight drive with standoff's EKF and steps LVFG once: the installed headers and
// libraries work on their own (nmpc_options.h: with the header-only options module they include).
// Prints the final position error in metres.
#include <cmath>
#include <cstdio>

#include "guidance/lvfg.h"
#include "guidance/nmpc_options.h"
#include "tracking/ekf.h"

int main() {
  using namespace standoff;
  tracking::Ekf ekf{tracking::EkfOptions{}};
  const Eigen::Vector2d uav(600, 0);
  const Eigen::Matrix2d R = Eigen::Vector2d(25.0, 0.0036).asDiagonal();
  Eigen::Vector2d car(0, 0);
  for (int k = 0; k < 40; ++k) {
    car.x() = 10.0 * 0.5 * k;  // 10 m/s along x
    const Eigen::Vector2d d = car - uav;
    ekf.predict();
    ekf.update(tracking::Measurement{d.norm(), std::atan2(d.y(), d.x())}, uav, R);
  }
  guidance::UavState state;
  state << 600, 0, M_PI / 2, 40, 0;
  const guidance::LvfgCommand c =
      guidance::lvfgCommand(state, tracking::positionOf(ekf.state()), Eigen::Vector2d(10, 0), M_PI,
                            M_PI, guidance::LvfgOptions{}, guidance::AircraftLimits{});
  const double error = (tracking::positionOf(ekf.state()) - car).norm();
  std::printf("%.3f %.3f\n", error, c.u(0));
  if (!guidance::NmpcOptions{}.validate().empty()) return 1;
  return error < 50 && std::isfinite(c.u(0)) ? 0 : 1;
}
