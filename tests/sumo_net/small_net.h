#pragma once
// A hand-written SUMO network small enough to read: two normal edges (one closed to cars), one
// internal edge, an internal junction (to be skipped) and a traffic light.
#include <fstream>
#include <string>

namespace standoff::sumo_net::test {

inline const char* smallNetXml() {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<net version="1.9" junctionCornerDetail="5">
    <location netOffset="0.00,0.00" convBoundary="-10.00,-5.00,190.00,95.00" origBoundary="0,0,1,1" projParameter="!"/>
    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" speed="6.50" length="5.00" shape="98.00,-1.60 103.00,-1.60"/>
    </edge>
    <edge id="road" from="J0" to="J1" priority="3" type="main">
        <lane id="road_0" index="0" speed="11.11" length="98.00" width="3.50" shape="0.00,-4.80 98.00,-4.80"/>
        <lane id="road_1" index="1" speed="13.89" length="98.00" shape="0.00,-1.60 98.00,-1.60"/>
    </edge>
    <edge id="footway" from="J1" to="J2" priority="1">
        <lane id="footway_0" index="0" allow="pedestrian bicycle" speed="5.00" length="80.00" shape="103.00,-1.60 183.00,-1.60,0.00"/>
    </edge>
    <junction id="J0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-6.40"/>
    <junction id="J1" type="traffic_light" x="100.00" y="0.00" incLanes="road_0 road_1" intLanes=":J1_0_0" shape="98.00,0.00 103.00,0.00 103.00,-6.40 98.00,-6.40"/>
    <junction id=":J1_0_0" type="internal" x="100.00" y="-1.60" incLanes="" intLanes=""/>
    <junction id="J2" type="dead_end" x="183.00" y="0.00" incLanes="" intLanes=""/>
</net>
)";
}

inline void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace standoff::sumo_net::test
