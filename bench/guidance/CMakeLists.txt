standoff_bench(guidance_nmpc_bench SOURCES nmpc_bench.cpp
               ${PROJECT_SOURCE_DIR}/tests/guidance/closed_loop_harness.cpp LIBS guidance)
standoff_bench(guidance_closed_loop_sweep SOURCES closed_loop_sweep_bench.cpp
               ${PROJECT_SOURCE_DIR}/tests/guidance/closed_loop_harness.cpp LIBS guidance)
