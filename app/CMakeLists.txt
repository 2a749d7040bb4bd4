find_package(CLI11 REQUIRED)

add_executable(standoff main.cpp run_command.cpp render_command.cpp batch_command.cpp merge_command.cpp
                        video_renderer.cpp option_suggestion.cpp scenario_name.cpp)
target_include_directories(standoff PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(standoff PRIVATE common record sumo_net cosim render batch CLI11::CLI11)
target_compile_definitions(standoff PRIVATE STANDOFF_VERSION="${PROJECT_VERSION}")
