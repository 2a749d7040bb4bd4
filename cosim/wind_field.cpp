#include "cosim/wind_field.h"

#include "cosim/seeds.h"

namespace standoff::cosim {

WindField::WindField(const guidance::WindSection& wind, const guidance::UavSection& uav, double Ts,
                     uint64_t seed)
    : mean_(guidance::steadyWind(wind.speed_mps, wind.from_deg)) {
  // The low-altitude model's u axis is the mean wind's direction; in calm air, x.
  const Eigen::Vector2d u_axis = mean_.norm() > 0 ? mean_.normalized() : Eigen::Vector2d::UnitX();
  gust_axes_.col(0) = u_axis;
  gust_axes_.col(1) = Eigen::Vector2d(-u_axis.y(), u_axis.x());
  const guidance::DrydenScales scales = guidance::drydenScales(wind.turbulence, uav.altitude_m);
  gusts_.reserve(uav.count);
  // Taylor's frozen field at the nominal airspeed: the shaping filters are fixed for the run.
  for (int i = 0; i < uav.count; ++i)
    gusts_.emplace_back(scales, uav.v0, Ts, deriveSeed(seed, SeedStream::Wind, i));
}

void WindField::advance() {
  for (guidance::DrydenGust& g : gusts_) g.advance();
}

}  // namespace standoff::cosim
