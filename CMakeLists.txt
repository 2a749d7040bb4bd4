cmake_minimum_required(VERSION 3.25)
project(standoff VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
# CI (scripts/test) turns this on so that a new warning fails the build instead of scrolling by.
option(STANDOFF_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
if(STANDOFF_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()
# __FILE__ (in assertions) names files relative to the source tree: an installed binary must not
# carry the path of the tree it was built from.
add_compile_options(-ffile-prefix-map=${PROJECT_SOURCE_DIR}/=)

option(STANDOFF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STANDOFF_BUILD_BENCH "Build the Google Benchmark programs" ON)
# The Python package (python/, pybind11): its extension module links the static module libraries,
# so they are built position-independent.
option(STANDOFF_BUILD_PYTHON "Build the standoff Python package" ON)
if(STANDOFF_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

include(GNUInstallDirs)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# The files the program reads at run time, in the layout an install has (share/standoff/ beside
# bin/), so the build tree runs exactly like an installed prefix (common/resources.h).
set(STANDOFF_RESOURCES
  sumo_net/default/urban.net.xml.gz
  render/figures.py)
foreach(resource ${STANDOFF_RESOURCES})
  get_filename_component(name ${resource} NAME)
  configure_file(${resource} ${CMAKE_BINARY_DIR}/share/standoff/${name} COPYONLY)
endforeach()
# The shipped scenarios, by name for --config (default, paper): share/standoff/config/.
set(STANDOFF_SCENARIOS config/default.yaml config/paper.yaml)
foreach(scenario ${STANDOFF_SCENARIOS})
  get_filename_component(name ${scenario} NAME)
  configure_file(${scenario} ${CMAKE_BINARY_DIR}/share/standoff/config/${name} COPYONLY)
endforeach()

# Modules: dependencies point one way (tracking, guidance <- cosim -> render; sumo_net used by both;
# batch runs `standoff run` as processes and needs only common, render's box plot and cosim's
# seed streams; common is the leaf every module may use, options the header-only key declarations
# that tracking and guidance build their scenario sections with).
add_subdirectory(common)
add_subdirectory(options)
add_subdirectory(record)
add_subdirectory(tracking)
add_subdirectory(guidance)
add_subdirectory(sumo_net)
add_subdirectory(render)
add_subdirectory(cosim)
add_subdirectory(batch)
add_subdirectory(app)
if(STANDOFF_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# Install: bin/standoff, share/standoff/ (the resources above), and the estimator and guidance
# libraries (plain Eigen) with their headers and a CMake package, so another project can
# find_package(standoff) and link standoff::tracking / standoff::guidance.
install(TARGETS standoff RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${STANDOFF_RESOURCES} DESTINATION ${CMAKE_INSTALL_DATADIR}/standoff)
install(FILES ${STANDOFF_SCENARIOS} DESTINATION ${CMAKE_INSTALL_DATADIR}/standoff/config)
install(TARGETS tracking guidance options EXPORT standoffTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(module tracking guidance options)
  install(DIRECTORY ${module}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/standoff/${module}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(EXPORT standoffTargets NAMESPACE standoff::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/standoff)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/standoffConfig.cmake.in
  ${CMAKE_BINARY_DIR}/standoffConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/standoff)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/standoffConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/standoffConfig.cmake ${CMAKE_BINARY_DIR}/standoffConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/standoff)

if(STANDOFF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STANDOFF_BUILD_BENCH)
  add_subdirectory(bench)
endif()
