# record: the run's record, timeseries.csv (its columns, rows, writer and reader) and traffic.csv (the vehicles around the target). A leaf: the
# simulation writes it, the renderer, the batch and the tools read it, and it needs nothing else.
add_library(record STATIC timeseries.cpp traffic.cpp)
add_library(standoff::record ALIAS record)
target_include_directories(record PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
