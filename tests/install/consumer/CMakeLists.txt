# A project of a user's: it builds against an installed standoff through find_package.
cmake_minimum_required(VERSION 3.25)
project(standoff_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(standoff 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE standoff::tracking standoff::guidance)
