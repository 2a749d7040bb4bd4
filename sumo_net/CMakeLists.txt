# Road geometry from SUMO .net.xml(.gz) files, random background trips and OSM import. No libsumo.
find_package(ZLIB REQUIRED)
# The network reader streams the XML through expat (Debian's libexpat1-dev): no document tree.
find_package(EXPAT REQUIRED)
# Geo-referenced networks' lon/lat come from PROJ (Debian's libproj-dev), as in SUMO itself.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PROJ REQUIRED IMPORTED_TARGET proj)
# Debian's libtinyxml2-dev ships a CMake package (tinyxml2::tinyxml2); fall back to a plain search.
find_package(tinyxml2 CONFIG QUIET)
if(NOT TARGET tinyxml2::tinyxml2)
  find_path(TINYXML2_INCLUDE_DIR tinyxml2.h REQUIRED)
  find_library(TINYXML2_LIBRARY tinyxml2 REQUIRED)
  add_library(tinyxml2::tinyxml2 UNKNOWN IMPORTED)
  set_target_properties(tinyxml2::tinyxml2 PROPERTIES IMPORTED_LOCATION ${TINYXML2_LIBRARY}
                                                      INTERFACE_INCLUDE_DIRECTORIES ${TINYXML2_INCLUDE_DIR})
endif()

add_library(sumo_net STATIC
  file_bytes.cpp
  lane_access.cpp
  shape_text.cpp
  road_network.cpp
  road_map_builder.cpp
  random_trips.cpp
  osm_import.cpp
  buildings.cpp
  geo_projection.cpp
  xml_text.cpp)
add_library(standoff::sumo_net ALIAS sumo_net)
target_include_directories(sumo_net PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sumo_net PUBLIC tracking Eigen3::Eigen PRIVATE common tinyxml2::tinyxml2 EXPAT::EXPAT ZLIB::ZLIB PkgConfig::PROJ)

# Development tool: background trips for plain `sumo` (used by scripts/build-default-network --verify).
add_executable(sumo_net_random_trips tools/random_trips_main.cpp)
target_link_libraries(sumo_net_random_trips PRIVATE sumo_net)
