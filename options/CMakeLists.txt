# options: how an options struct declares its keys once (name, field, range, doc) and how an enum
# declares its names once. Header-only and domain-free, so the installed Eigen-only libraries
# (tracking, guidance) can declare their scenario sections with it.
add_library(options INTERFACE)
add_library(standoff::options ALIAS options)
target_include_directories(options INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                             $<INSTALL_INTERFACE:include/standoff>)
