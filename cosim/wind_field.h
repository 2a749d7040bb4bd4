#pragma once
// The wind each aircraft of a team flies in: the scenario's steady wind plus, per slot, its own
// Dryden gusts (guidance/dryden.h) in the mean wind's axes, held over each control period. The
// gusts of a slot depend on the run's seed and the slot only, so the aircraft in one slot of
// every law meet the same air, as they meet the same radar noise.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "guidance/dryden.h"
#include "guidance/guidance_keys.h"

namespace standoff::cosim {

class WindField {
 public:
  WindField(const guidance::WindSection& wind, const guidance::UavSection& uav, double Ts,
            uint64_t seed);

  // The wind at the aircraft of `slot` over the current control period, m/s (x east, y north).
  Eigen::Vector2d at(int slot) const { return mean_ + gust_axes_ * gusts_[slot].gust(); }
  const Eigen::Vector2d& mean() const { return mean_; }
  // On to the next period.
  void advance();

 private:
  Eigen::Vector2d mean_;
  Eigen::Matrix2d gust_axes_;  // columns: the u axis (along the mean wind), the v axis (across)
  std::vector<guidance::DrydenGust> gusts_;
};

}  // namespace standoff::cosim
