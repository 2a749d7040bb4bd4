// The tracker registry: names, the default model, and the estimator each key builds.
#include "cosim/tracker_registry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "cosim/run_road_map.h"
#include "cosim/team.h"
#include "tracking/ekf_tracker.h"
#include "tracking/road_tracker.h"

namespace standoff::cosim {
namespace {

TEST(TrackerRegistry, AnAgentTracksWithTheSingerModelUnlessToldOtherwise) {
  EXPECT_EQ(AgentConfig{}.tracker, TrackerModel::Singer);
}

TEST(TrackerRegistry, ANameParsesBackToItsModel) {
  EXPECT_STREQ(trackerModelName(TrackerModel::Singer), "singer");
  EXPECT_STREQ(trackerModelName(TrackerModel::Road), "road");
  EXPECT_EQ(options::parseEnum<TrackerModel>("tracking.model", "singer"), TrackerModel::Singer);
  EXPECT_EQ(options::parseEnum<TrackerModel>("tracking.model", "road"), TrackerModel::Road);
  EXPECT_THROW(options::parseEnum<TrackerModel>("tracking.model", "kalman"), options::OptionError);
  // Names are exact.
  EXPECT_THROW(options::parseEnum<TrackerModel>("tracking.model", "Singer"), options::OptionError);
}

// A straight one-lane road along x, for the road tracker's registration.
std::shared_ptr<const tracking::RoadMap> straightRoad() {
  tracking::RoadLane lane;
  lane.id = "e0_0";
  lane.points = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1000, 0)};
  lane.speed_limit_mps = 13.9;
  return std::make_shared<const tracking::RoadMap>(std::vector<tracking::RoadLane>{lane},
                                                   std::vector<tracking::RoadJunction>{});
}

TEST(TrackerRegistry, RoadIsTheRoadTrackerOnTheGivenMapWithTheScenariosOffRoadFilter) {
  AgentConfig config;
  config.tracker = TrackerModel::Road;
  config.ekf.sigma_a = 1.5;
  config.road_map = straightRoad();
  const std::unique_ptr<tracking::TargetTracker> tracker = makeTargetTracker(config);
  const auto* road = dynamic_cast<const tracking::RoadTracker*>(tracker.get());
  ASSERT_NE(road, nullptr);
  EXPECT_EQ(&road->map(), config.road_map.get());
  EXPECT_FALSE(tracker->hasTrack());
}

TEST(TrackerRegistry, RoadWithoutAMapIsRefused) {
  AgentConfig config;
  config.tracker = TrackerModel::Road;
  EXPECT_THROW(makeTargetTracker(config), std::invalid_argument);
  // Without a map the agents track with singer (trackerFallbackNote tells the user).
  Scenario s;
  s.tracker.model = TrackerModel::Road;
  EXPECT_EQ(agentConfig(s, Law::Nmpc, 0).tracker, TrackerModel::Singer);
  EXPECT_EQ(agentConfig(s, Law::Nmpc, 0, straightRoad()).tracker, TrackerModel::Road);
}

TEST(TrackerRegistry, ARunWithoutANetworkTracksWithSingerAndSaysSo) {
  const TrackerModel flown = flownTrackerModel(TrackerModel::Road, false);
  EXPECT_EQ(flown, TrackerModel::Singer);
  EXPECT_NE(trackerFallbackNote(TrackerModel::Road, flown).find("tracking.model"),
            std::string::npos);
  EXPECT_EQ(flownTrackerModel(TrackerModel::Road, true), TrackerModel::Road);
  EXPECT_TRUE(trackerFallbackNote(TrackerModel::Road, TrackerModel::Road).empty());
  EXPECT_EQ(flownTrackerModel(TrackerModel::Singer, false), TrackerModel::Singer);
  EXPECT_TRUE(trackerFallbackNote(TrackerModel::Singer, TrackerModel::Singer).empty());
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
