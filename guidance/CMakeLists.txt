# Placeholder until the module's sources land.
add_library(guidance INTERFACE)
target_include_directories(guidance INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(guidance INTERFACE Eigen3::Eigen)
