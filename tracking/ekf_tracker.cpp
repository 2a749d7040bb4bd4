#include "tracking/ekf_tracker.h"

#include <algorithm>

#include "tracking/target_prediction.h"
#include "tracking/track_fusion.h"

namespace standoff::tracking {

EkfTracker::EkfTracker(const EkfOptions& options, int max_partners) : ekf_(options) {
  partners_.reserve(std::max(0, max_partners));
}

bool EkfTracker::step(const std::optional<Measurement>& z, const Eigen::Vector2d& uav_pos,
                      const Eigen::Matrix2d& R) {
  ekf_.predict();
  if (!z) return false;
  const UpdateStatus status = ekf_.update(*z, uav_pos, R);
  return status == UpdateStatus::Accepted || status == UpdateStatus::Initialised;
}

void EkfTracker::addPartner(const Track& track, int age_steps) {
  // A delayed track is brought to the present with the target model before it is fused.
  Track t = track;
  const TargetMatrix& F = ekf_.transition();
  const TargetMatrix& Q = ekf_.processNoise();
  for (int age = age_steps; age > 0; --age) {
    t.x = F * t.x;
    t.P = F * t.P * F.transpose() + Q;
  }
  partners_.push_back(t);
}

bool EkfTracker::fuse(Track& fused) const {
  if (ekf_.initialised()) {
    const Track own = ekf_.track();
    if (partners_.empty())
      fused = own;
    else if (partners_.size() == 1)
      fused = fuseTwoTracks(own, partners_.front());
    else
      fused = fuseTracks(own, partners_);
    return true;
  }
  if (partners_.empty()) return false;
  fused = partners_.front();
  return true;
}

void EkfTracker::predictPositions(const TargetVector& x,
                                  Eigen::Ref<Eigen::Matrix2Xd> positions) const {
  predictTargetPositions(x, ekf_.transition(), positions);
}

}  // namespace standoff::tracking
