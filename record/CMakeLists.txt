# record: the run's record: timeseries.csv (its columns, rows, writer and reader), traffic.csv and
# signals.csv (the vehicles and lights around the target), and the CSV pieces their readers share.
# A leaf: the simulation writes it, the renderer, the batch and the tools read it, and it needs
# nothing else.
add_library(record STATIC csv_fields.cpp timeseries.cpp traffic.cpp buildings.cpp)
add_library(standoff::record ALIAS record)
target_include_directories(record PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
