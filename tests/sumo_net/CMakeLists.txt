find_package(ZLIB REQUIRED)  # the gzip test writes a compressed net itself
standoff_test(sumo_net_test
  SOURCES
    lane_access_test.cpp
    shape_text_test.cpp
    road_network_test.cpp
    bundled_network_test.cpp
    random_trips_test.cpp
    osm_import_test.cpp
    xml_text_test.cpp
    road_map_builder_test.cpp
    geo_projection_test.cpp
    buildings_test.cpp
  LIBS sumo_net ZLIB::ZLIB GTest::gmock)
