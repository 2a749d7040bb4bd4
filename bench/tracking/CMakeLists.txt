standoff_bench(tracking_bench SOURCES tracking_bench.cpp LIBS tracking)
