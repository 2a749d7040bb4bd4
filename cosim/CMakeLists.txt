find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_path(SUMO_INCLUDE_DIR libsumo/libsumo.h REQUIRED)
find_library(SUMO_LIBSUMO sumocpp REQUIRED)
find_library(SUMO_LIBTRACI tracicpp REQUIRED)
find_path(TINYXML2_INCLUDE_DIR tinyxml2.h REQUIRED)
find_library(TINYXML2_LIBRARY tinyxml2 REQUIRED)

add_library(cosim STATIC
  callback_law.cpp
  chase.cpp
  chase_loop.cpp
  fault_metrics.cpp
  fcd_observer.cpp
  geo_tracks_observer.cpp
  fused_track_sampler.cpp
  interrupt.cpp
  law_registry.cpp
  libsumo_source.cpp
  link.cpp
  lvfg_law.cpp
  metrics.cpp
  nmpc_law.cpp
  placement.cpp
  prediction_metrics.cpp
  replay_files.cpp
  run_folder.cpp
  route_vehicles.cpp
  run_inputs.cpp
  run_road_map.cpp
  run_buildings.cpp
  run_signals.cpp
  scenario.cpp
  summary_json.cpp
  sumocfg.cpp
  sumo_gui.cpp
  sumo_messages.cpp
  scratch_dir.cpp
  team.cpp
  wind_field.cpp
  team_view.cpp
  traci_relay.cpp
  traci_server_check.cpp
  traci_source.cpp
  tracker_registry.cpp
  trajectory_source.cpp
  uav_agent.cpp
)
add_library(standoff::cosim ALIAS cosim)
target_include_directories(cosim PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${SUMO_INCLUDE_DIR} ${TINYXML2_INCLUDE_DIR})
target_link_libraries(cosim
  PUBLIC common options record tracking guidance sumo_net nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE yaml-cpp Threads::Threads ${SUMO_LIBSUMO} ${SUMO_LIBTRACI} ${TINYXML2_LIBRARY})
target_compile_definitions(cosim PRIVATE
  STANDOFF_VERSION="${PROJECT_VERSION}")
