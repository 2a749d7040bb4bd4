#pragma once
// The paper's estimator behind the TargetTracker seam: a local EKF on the Singer model, partner
// tracks brought to now with the same model, two-track fusion for one partner (eqs. 23-24) and
// sequential covariance intersection for more, and the Singer prediction over the horizon.
#include <vector>

#include "tracking/ekf.h"
#include "tracking/target_tracker.h"

namespace standoff::tracking {

class EkfTracker : public TargetTracker {
 public:
  // max_partners: the most partner tracks one fusion takes (team size - 1), reserved up front.
  EkfTracker(const EkfOptions& options, int max_partners);

  bool step(const std::optional<Measurement>& z, const Eigen::Vector2d& uav_pos,
            const Eigen::Matrix2d& R) override;
  bool hasTrack() const override { return ekf_.initialised(); }
  Track localTrack() const override { return ekf_.track(); }
  double lastNis() const override { return ekf_.lastNis(); }
  void clearPartners() override { partners_.clear(); }
  void addPartner(const Track& track, int age_steps) override;
  bool fuse(Track& fused) const override;
  void predictPositions(const TargetVector& x,
                        Eigen::Ref<Eigen::Matrix2Xd> positions) const override;

  // The filter itself, for its own tests; the agent sees only the TargetTracker interface.
  const Ekf& ekf() const { return ekf_; }

 private:
  Ekf ekf_;
  std::vector<Track> partners_;  // this step's partner tracks, brought to now
};

}  // namespace standoff::tracking
