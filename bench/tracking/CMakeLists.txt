standoff_bench(tracking_bench SOURCES tracking_bench.cpp LIBS tracking)
standoff_bench(road_tracking_bench SOURCES road_tracking_bench.cpp LIBS tracking sumo_net)
