standoff_test(record_timeseries_test SOURCES timeseries_test.cpp LIBS record)
standoff_test(record_traffic_test SOURCES traffic_test.cpp LIBS record GTest::gmock)
standoff_test(record_buildings_test SOURCES buildings_test.cpp LIBS record GTest::gmock)
