#include "sumo_net/geo_projection.h"

#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sumo_net/road_network.h"
#include "sumo_net/small_net.h"
#include "sumo_net/temp_dir.h"

namespace standoff::sumo_net {
namespace {

using test::TempDir;
using test::writeText;

const char* kUtm33 = "+proj=utm +zone=33 +ellps=WGS84 +datum=WGS84 +units=m +no_defs";

std::string netWithLocation(const std::string& location) {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<net version="1.9">
    )" + location +
         R"(
    <edge id="road" from="J0" to="J1" priority="3">
        <lane id="road_0" index="0" speed="13.89" length="98.00" shape="0.00,-1.60 98.00,-1.60"/>
    </edge>
</net>
)";
}

TEST(NetworkLocation, IsReadFromTheNetwork) {
  TempDir dir;
  writeText(dir.file("geo.net.xml"),
            netWithLocation(R"(<location netOffset="-391440.03,-5820074.86" )"
                            R"(convBoundary="0.00,0.00,222.03,227.25" )"
                            R"(origBoundary="13.400000,52.520000,13.403200,52.522000" )"
                            R"(projParameter=")" +
                            std::string(kUtm33) + R"("/>)"));
  const RoadNetwork net = loadRoadNetwork(dir.file("geo.net.xml"));
  EXPECT_DOUBLE_EQ(net.location.net_offset.x(), -391440.03);
  EXPECT_DOUBLE_EQ(net.location.net_offset.y(), -5820074.86);
  EXPECT_THAT(net.location.orig_boundary, testing::ElementsAre(13.4, 52.52, 13.4032, 52.522));
  EXPECT_EQ(net.location.proj_parameter, kUtm33);
  EXPECT_TRUE(net.location.geoReferenced());
}

TEST(NetworkLocation, AMalformedOffsetIsNamed) {
  TempDir dir;
  writeText(dir.file("bad.net.xml"),
            netWithLocation(R"(<location netOffset="1,2,3,x" projParameter="!"/>)"));
  try {
    loadRoadNetwork(dir.file("bad.net.xml"));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("netOffset"));
  }
}

TEST(NetworkLocation, OnlyAProjDefinitionIsAGeoReference) {
  NetworkLocation location;
  EXPECT_FALSE(location.geoReferenced());
  location.proj_parameter = "!";  // netgenerate's and hand-written networks: no projection
  EXPECT_FALSE(location.geoReferenced());
  location.proj_parameter = "-";  // SUMO's own simple projection
  EXPECT_FALSE(location.geoReferenced());
  location.proj_parameter = kUtm33;
  EXPECT_TRUE(location.geoReferenced());
}

// Reference values from pyproj 3.4.1 (PROJ 9.1.1), the library sumolib converts with.
TEST(GeoProjection, InvertsTheNetworksProjectionAfterItsOffset) {
  const GeoProjection geo(kUtm33, {-391440.03, -5820074.86});
  const Eigen::Vector2d berlin = geo.lonLat({100.0, 200.0});
  EXPECT_NEAR(berlin.x(), 13.401409499020115, 1e-10);
  EXPECT_NEAR(berlin.y(), 52.52177404452236, 1e-10);
  // The zone's central meridian (15 deg E) at the equator is its false easting.
  const GeoProjection equator(kUtm33, {0, 0});
  const Eigen::Vector2d origin = equator.lonLat({500000.0, 0.0});
  EXPECT_NEAR(origin.x(), 15.0, 1e-10);
  EXPECT_NEAR(origin.y(), 0.0, 1e-10);
}

TEST(GeoProjection, ANetworkWithoutProjectionHasNone) {
  RoadNetwork net;
  net.location.proj_parameter = "!";
  EXPECT_EQ(networkProjection(net), nullptr);
}

TEST(GeoProjection, AProjectionProjDoesNotKnowIsRefusedByName) {
  RoadNetwork net;
  net.path = "city.net.xml";
  net.location.proj_parameter = "+proj=nosuchprojection +zone=33";
  try {
    networkProjection(net);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("city.net.xml"));
    EXPECT_THAT(e.what(), testing::HasSubstr("+proj=nosuchprojection"));
  }
}

}  // namespace
}  // namespace standoff::sumo_net
