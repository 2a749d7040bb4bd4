find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)

set(STANDOFF_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# standoff_test(NAME SOURCES a.cpp ... LIBS lib ...): one GoogleTest program, registered with ctest.
function(standoff_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main nlohmann_json::nlohmann_json)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE STANDOFF_TEST_DATA_DIR="${STANDOFF_TEST_DATA_DIR}"
                                             STANDOFF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
endfunction()

foreach(module common options tracking guidance sumo_net record render cosim batch slurm e2e install structure)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
if(STANDOFF_BUILD_PYTHON)
  add_subdirectory(python)
endif()
