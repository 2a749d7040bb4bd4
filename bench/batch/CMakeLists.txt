standoff_bench(batch_report_bench SOURCES report_bench.cpp LIBS batch)
