# Placeholder until the module's sources land.
add_library(sumo_net INTERFACE)
target_include_directories(sumo_net INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(sumo_net INTERFACE Eigen3::Eigen)
