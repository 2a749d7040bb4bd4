#include "sumo_net/lane_access.h"

#include <gtest/gtest.h>

namespace standoff::sumo_net {
namespace {

TEST(PassengerAllowed, NoAttributesAllowsEveryClass) {
  EXPECT_TRUE(passengerAllowed(nullptr, nullptr));
}

TEST(PassengerAllowed, AllowListMustNamePassenger) {
  EXPECT_TRUE(passengerAllowed("bus passenger taxi", nullptr));
  EXPECT_FALSE(passengerAllowed("pedestrian bicycle", nullptr));
}

TEST(PassengerAllowed, AllowAllAllowsPassenger) { EXPECT_TRUE(passengerAllowed("all", nullptr)); }

TEST(PassengerAllowed, DisallowListExcludesPassengerOnlyWhenNamed) {
  EXPECT_FALSE(passengerAllowed(nullptr, "pedestrian passenger"));
  EXPECT_TRUE(passengerAllowed(nullptr, "pedestrian bicycle"));
  EXPECT_FALSE(passengerAllowed(nullptr, "all"));
}

TEST(PassengerAllowed, NonEmptyAllowWinsOverDisallowLikeSumo) {
  EXPECT_TRUE(passengerAllowed("passenger", "passenger"));
}

TEST(PassengerAllowed, EmptyAllowCountsAsAbsent) {
  EXPECT_TRUE(passengerAllowed("", nullptr));
  EXPECT_FALSE(passengerAllowed(" ", "passenger"));
}

TEST(VClassListContains, MatchesWholeTokensOnly) {
  EXPECT_FALSE(vClassListContains("passengerX bus", "passenger"));
  EXPECT_TRUE(vClassListContains("  bus\tpassenger ", "passenger"));
}

}  // namespace
}  // namespace standoff::sumo_net
