#include "cosim/fused_track_sampler.h"

#include "tracking/types.h"

namespace standoff::cosim {

FusedTrackSampler::FusedTrackSampler(double Ts)
    : horizon_steps_(predictionHorizonSteps(Ts)), predicted_(2, predictionColumns(Ts)) {}

void FusedTrackSampler::fill(const LawStep& law, std::vector<FusedTrackSample>& tracks) {
  for (int i = 0; i < law.team.size(); ++i) {
    const UavSample& u = law.samples[i];
    if (u.lost || !u.has_estimate) continue;
    const tracking::Track& fused = law.decisions[i].fused;
    FusedTrackSample& out = tracks[i];
    out.position_cov << fused.P(tracking::kPosX, tracking::kPosX),
        fused.P(tracking::kPosX, tracking::kPosY), fused.P(tracking::kPosY, tracking::kPosX),
        fused.P(tracking::kPosY, tracking::kPosY);
    law.team.agent(i).tracker().predictPositions(fused.x, predicted_);
    for (int j = 0; j < kPredictionHorizons; ++j)
      out.predicted[j] = predicted_.col(horizon_steps_[j]);
  }
}

}  // namespace standoff::cosim
