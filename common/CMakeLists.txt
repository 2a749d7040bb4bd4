# common: what every module may use and that knows no domain: shipped-resource lookup, the one
# child-process launcher, the one atomic-file writer, the UAV slots' colours.
add_library(common STATIC atomic_file.cpp resources.cpp subprocess.cpp)
add_library(standoff::common ALIAS common)
target_include_directories(common PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
