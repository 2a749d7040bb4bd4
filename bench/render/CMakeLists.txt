standoff_bench(render_bench SOURCES render_bench.cpp LIBS render)
target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
