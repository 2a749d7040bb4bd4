#pragma once
// The seam between a UAV agent and its target estimator. The agent hands it its radar returns
// and its partners' tracks; it answers with the local track to send, the fused track to guide
// on, and that track predicted over the horizon. EkfTracker (the paper's EKF, track fusion and
// Singer prediction) is one estimator; another is one new class behind this interface.
#include <limits>
#include <optional>

#include <Eigen/Core>

#include "tracking/types.h"

namespace standoff::tracking {

class TargetTracker {
 public:
  virtual ~TargetTracker() = default;

  // One filter period, then the radar return if one came (seen from uav_pos with noise
  // covariance R). True when the return was used: absorbed, or the track started from it.
  virtual bool step(const std::optional<Measurement>& z, const Eigen::Vector2d& uav_pos,
                    const Eigen::Matrix2d& R) = 0;
  // True once the local estimate exists (from this agent's own radar).
  virtual bool hasTrack() const = 0;
  // The local (unfused) track, for the partners. Meaningful only once hasTrack().
  virtual Track localTrack() const = 0;
  // The normalised innovation squared of the last radar return tested against the local track
  // (for consistency checks); NaN before the first one, and for an estimator without a single
  // innovation to report (the default).
  virtual double lastNis() const { return std::numeric_limits<double>::quiet_NaN(); }

  // One fusion per control step: clearPartners(), addPartner() for each partner's track as it
  // arrived, age_steps old, then fuse(). Must not allocate.
  virtual void clearPartners() = 0;
  virtual void addPartner(const Track& track, int age_steps) = 0;
  // The local track fused with the partners' added since clearPartners(), or the first partner's
  // before a local one exists; false (and `fused` untouched) when nothing is known yet.
  virtual bool fuse(Track& fused) const = 0;

  // Column k of `positions` (k = 0 .. cols - 1) gets the target position predicted k periods
  // ahead of the estimate x.
  virtual void predictPositions(const TargetVector& x,
                                Eigen::Ref<Eigen::Matrix2Xd> positions) const = 0;
};

}  // namespace standoff::tracking
