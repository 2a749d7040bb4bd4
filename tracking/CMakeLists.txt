# Placeholder until the module's sources land.
add_library(tracking INTERFACE)
target_include_directories(tracking INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(tracking INTERFACE Eigen3::Eigen)
