standoff_test(record_timeseries_test SOURCES timeseries_test.cpp LIBS record)
