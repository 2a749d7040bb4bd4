# Tests of batch/: statistics, runs.jsonl, report (unit), and `standoff batch`/`merge` on
# real SUMO (end to end).
# Sources are named from CMAKE_CURRENT_LIST_DIR so that the file also works when include()d.
standoff_test(batch_unit_test
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/statistics_test.cpp ${CMAKE_CURRENT_LIST_DIR}/run_log_test.cpp
          ${CMAKE_CURRENT_LIST_DIR}/report_test.cpp ${CMAKE_CURRENT_LIST_DIR}/batch_options_test.cpp
          ${CMAKE_CURRENT_LIST_DIR}/progress_test.cpp
  LIBS batch)

standoff_test(batch_e2e_test
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/batch_cli.cpp ${CMAKE_CURRENT_LIST_DIR}/batch_e2e_test.cpp
  LIBS batch)
add_dependencies(batch_e2e_test standoff)
target_compile_definitions(batch_e2e_test PRIVATE STANDOFF_BINARY="$<TARGET_FILE:standoff>")
