# Placeholder until the module's sources land.
add_library(render INTERFACE)
target_include_directories(render INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(render INTERFACE Eigen3::Eigen)
