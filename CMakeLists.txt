cmake_minimum_required(VERSION 3.25)
project(standoff VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)

option(STANDOFF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STANDOFF_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Modules: dependencies point one way (tracking, guidance <- cosim -> render; sumo_net used by both).
add_subdirectory(tracking)
add_subdirectory(guidance)
add_subdirectory(sumo_net)
add_subdirectory(render)
add_subdirectory(cosim)
add_subdirectory(app)

if(STANDOFF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STANDOFF_BUILD_BENCH)
  add_subdirectory(bench)
endif()
