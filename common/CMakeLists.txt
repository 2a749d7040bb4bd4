# common: what every module may use and that knows no domain (shipped-resource lookup).
add_library(common STATIC resources.cpp)
add_library(standoff::common ALIAS common)
target_include_directories(common PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
