# Tests of common/: the child-process launcher, the atomic-file writer and the option keys.
standoff_test(common_test SOURCES subprocess_test.cpp atomic_file_test.cpp option_keys_test.cpp
              LIBS common)
