# tracking: Singer target model, MTIR radar, EKF, track-to-track fusion. Eigen only.
add_library(tracking STATIC
  singer_model.cpp
  radar.cpp
  ekf.cpp
  track_fusion.cpp
  target_prediction.cpp
  ekf_tracker.cpp
  road_index.cpp
  road_map.cpp
  road_hypothesis.cpp
  road_hypotheses.cpp
  road_signals.cpp
  road_prediction.cpp
  turn_prior.cpp
  route_turns.cpp
  road_tracker.cpp
  line_of_sight.cpp
)
add_library(standoff::tracking ALIAS tracking)
target_include_directories(tracking PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                           $<INSTALL_INTERFACE:include/standoff>)
target_link_libraries(tracking PUBLIC Eigen3::Eigen options)
