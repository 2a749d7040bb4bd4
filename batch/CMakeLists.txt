# batch: many chases as `standoff run` worker processes (common/subprocess.h), runs.jsonl with
# resume, shard merge, sweep, report. It needs no simulation code: from cosim only the seed
# streams and the duration bound (headers, hence PRIVATE), from render the box plot.
find_package(nlohmann_json 3 REQUIRED)

add_library(batch STATIC
  batch_options.cpp
  batch_runner.cpp
  merge.cpp
  progress.cpp
  report.cpp
  report_figure.cpp
  report_markdown.cpp
  run_log.cpp
  statistics.cpp
  sweep.cpp
  worker_log.cpp
)
add_library(standoff::batch ALIAS batch)
target_include_directories(batch PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(batch PUBLIC nlohmann_json::nlohmann_json PRIVATE common cosim render)
