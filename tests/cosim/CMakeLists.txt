standoff_test(cosim_test
  SOURCES scenario_test.cpp link_test.cpp metrics_test.cpp trajectory_source_test.cpp
          placement_test.cpp team_test.cpp fault_test.cpp team_view_test.cpp
          fault_metrics_test.cpp sumo_messages_test.cpp scratch_dir_test.cpp sumocfg_test.cpp
          traci_relay_test.cpp traci_server_check_test.cpp run_folder_test.cpp seed_text_test.cpp
          uav_agent_test.cpp fused_track_sampler_test.cpp tracker_registry_test.cpp
          run_signals_test.cpp external_law_test.cpp run_road_map_test.cpp
  LIBS cosim GTest::gmock)

# Interposes malloc to count allocations, so it must be its own executable.
standoff_test(cosim_allocation_test SOURCES team_allocation_test.cpp LIBS cosim)
