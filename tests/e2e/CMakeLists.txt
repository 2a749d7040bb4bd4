# End-to-end tests of the `standoff` command line, on real SUMO.
standoff_test(e2e_test
  SOURCES
    cli_harness.cpp
    run_e2e_test.cpp
    bad_input_e2e_test.cpp
    output_folder_e2e_test.cpp
    hostile_input_e2e_test.cpp
    sumo_messages_e2e_test.cpp
    sumo_inputs_e2e_test.cpp
    replay_e2e_test.cpp
    traci_e2e_test.cpp
    batch_write_failure_e2e_test.cpp
    golden_e2e_test.cpp
    red_team_e2e_test.cpp
    scenario_keys_e2e_test.cpp
    road_tracking_e2e_test.cpp
    cli_habits_e2e_test.cpp
    geo_outputs_e2e_test.cpp
    video_traffic_e2e_test.cpp
    sumo_gui_e2e_test.cpp
    wind_e2e_test.cpp
    detection_e2e_test.cpp
    occlusion_e2e_test.cpp
  LIBS cosim render tinyxml2)
add_dependencies(e2e_test standoff)
target_compile_definitions(e2e_test PRIVATE STANDOFF_BINARY="$<TARGET_FILE:standoff>")
