# The scale-out path on a real Slurm cluster: scripts/slurm/submit on a throw-away single-node
# cluster (tests/slurm/single_node_slurm.sh), as root; skipped otherwise. A shell script, so
# that the cluster is torn down by a trap whatever happens; it compares the results with
# same_batch_results, the comparison of the batch end-to-end tests.
add_executable(same_batch_results ${CMAKE_CURRENT_LIST_DIR}/same_batch_results.cpp
                                  ${PROJECT_SOURCE_DIR}/tests/batch/batch_cli.cpp)
# batch_cli.cpp is the end-to-end tests' helper: it names the binary and uses GoogleTest's
# temp dir, though same_batch_results calls neither.
target_link_libraries(same_batch_results PRIVATE batch GTest::gtest nlohmann_json::nlohmann_json)
target_include_directories(same_batch_results PRIVATE ${PROJECT_SOURCE_DIR}
                                                      ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(same_batch_results PRIVATE STANDOFF_BINARY="$<TARGET_FILE:standoff>")

add_test(NAME SlurmCluster.MergedArrayEqualsTheUnshardedBatch
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/run_slurm_cluster_test.sh $<TARGET_FILE:standoff>
                 $<TARGET_FILE:same_batch_results> ${PROJECT_SOURCE_DIR})
# RUN_SERIAL: under ctest -j the other end-to-end tests would compete for the node's CPUs.
set_tests_properties(SlurmCluster.MergedArrayEqualsTheUnshardedBatch
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 RUN_SERIAL TRUE)
