# Tests of common/: the child-process launcher and the atomic-file writer.
standoff_test(common_test SOURCES subprocess_test.cpp atomic_file_test.cpp
              LIBS common)
