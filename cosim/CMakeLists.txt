# Placeholder until the module's sources land.
add_library(cosim INTERFACE)
target_include_directories(cosim INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(cosim INTERFACE Eigen3::Eigen)
