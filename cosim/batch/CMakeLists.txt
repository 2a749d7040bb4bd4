# batch: many chases as worker processes, runs.jsonl with resume, shard merge, sweep, report.
add_library(batch STATIC
  batch_options.cpp
  batch_runner.cpp
  child_process.cpp
  merge.cpp
  progress.cpp
  report.cpp
  report_figure.cpp
  report_markdown.cpp
  run_log.cpp
  statistics.cpp
  sweep.cpp
)
add_library(standoff::batch ALIAS batch)
target_include_directories(batch PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(batch PUBLIC cosim render nlohmann_json::nlohmann_json)
# boxplot.py ships in share/standoff/, like figures.py (override: STANDOFF_BOXPLOT_SCRIPT).
