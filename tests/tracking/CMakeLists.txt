standoff_test(tracking_tests
  SOURCES
    line_of_sight_test.cpp
    singer_model_test.cpp
    angles_test.cpp
    radar_test.cpp
    ekf_test.cpp
    ekf_consistency_test.cpp
    team_fusion_consistency_test.cpp
    track_fusion_test.cpp
    target_prediction_test.cpp
    ekf_tracker_test.cpp
    road_map_test.cpp
    road_hypothesis_test.cpp
    road_tracker_test.cpp
    road_tracker_consistency_test.cpp
    road_prediction_test.cpp
    road_signals_test.cpp
    road_prediction_signals_test.cpp
    turn_prior_test.cpp
    route_turns_test.cpp
    road_hypotheses_test.cpp
    road_tracker_failure_modes_test.cpp
  LIBS tracking)

# Replaces the global operator new, so it must be its own executable.
standoff_test(tracking_allocation_tests
  SOURCES ekf_allocation_test.cpp
  LIBS tracking)

# Interposes malloc (tests/support/malloc_counter.h), so it must be its own executable.
standoff_test(road_tracker_allocation_tests
  SOURCES road_tracker_allocation_test.cpp
  LIBS tracking)
