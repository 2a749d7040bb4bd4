# Tests of options/: key ranges, values as text, enum names.
standoff_test(options_test SOURCES option_keys_test.cpp LIBS options)
