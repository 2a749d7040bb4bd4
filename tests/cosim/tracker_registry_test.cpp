// The tracker registry: names, the default model, and the estimator each key builds.
#include "cosim/tracker_registry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "tracking/ekf_tracker.h"

namespace standoff::cosim {
namespace {

TEST(TrackerRegistry, AnAgentTracksWithTheSingerModelUnlessToldOtherwise) {
  EXPECT_EQ(AgentConfig{}.tracker, TrackerModel::Singer);
}

TEST(TrackerRegistry, ANameParsesBackToItsModel) {
  EXPECT_STREQ(trackerModelName(TrackerModel::Singer), "singer");
  EXPECT_EQ(parseTrackerModel("singer"), TrackerModel::Singer);
  EXPECT_EQ(parseTrackerModel("kalman"), std::nullopt);
  EXPECT_EQ(parseTrackerModel("Singer"), std::nullopt);  // names are exact
  EXPECT_NE(std::string(trackerModelNames()).find("singer"), std::string::npos);
}

TEST(TrackerRegistry, SingerIsTheEkfTrackerWithTheAgentsFilterOptions) {
  AgentConfig config;
  config.ekf.alpha = 0.25;
  config.ekf.sigma_a = 1.5;
  const std::unique_ptr<tracking::TargetTracker> tracker = makeTargetTracker(config);
  const auto* ekf = dynamic_cast<const tracking::EkfTracker*>(tracker.get());
  ASSERT_NE(ekf, nullptr);
  EXPECT_EQ(ekf->ekf().options().alpha, 0.25);
  EXPECT_EQ(ekf->ekf().options().sigma_a, 1.5);
  EXPECT_FALSE(tracker->hasTrack());
  EXPECT_TRUE(std::isnan(tracker->lastNis()));
}

TEST(TrackerRegistry, AKeyWithoutARegistrationIsRefused) {
  AgentConfig config;
  config.tracker = static_cast<TrackerModel>(99);
  EXPECT_THROW(makeTargetTracker(config), std::invalid_argument);
  EXPECT_STREQ(trackerModelName(config.tracker), "?");
}

}  // namespace
}  // namespace standoff::cosim
