# The Python package `standoff` (pybind11): build/python/standoff/ holds the pure-Python half
# (copied from python/standoff/) and the compiled _core, so PYTHONPATH=build/python imports it.
# Debian's python3 is preferred when it exists: pybind11-dev, python3-dev and python3-pandas are
# its packages (another interpreter on PATH would lack them). Python3_EXECUTABLE overrides.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(package_dir ${CMAKE_BINARY_DIR}/python/standoff)
pybind11_add_module(standoff_python MODULE NO_EXTRAS
  chase_binding.cpp
  module.cpp
  observation.cpp)
set_target_properties(standoff_python PROPERTIES
  OUTPUT_NAME _core
  CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_include_directories(standoff_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(standoff_python PRIVATE cosim tracking)

set(STANDOFF_PYTHON_SOURCES standoff/__init__.py standoff/readers.py)
foreach(file ${STANDOFF_PYTHON_SOURCES})
  configure_file(${file} ${CMAKE_BINARY_DIR}/python/${file} COPYONLY)
endforeach()

# Installed into the interpreter's site directory under the install prefix (Debian's python3
# reads /usr/local/lib/python3.X/dist-packages); STANDOFF_PYTHON_INSTALL_DIR (relative to the
# prefix, or absolute) overrides. The
# package carries its own share/standoff/ (the bundled network), found from the module's folder
# (common/resources.h).
if(NOT STANDOFF_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/install_dir.py ${CMAKE_INSTALL_PREFIX}
    OUTPUT_VARIABLE site_dir OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  set(STANDOFF_PYTHON_INSTALL_DIR ${site_dir} CACHE STRING "Where cmake --install puts the standoff Python package")
endif()
install(TARGETS standoff_python LIBRARY DESTINATION ${STANDOFF_PYTHON_INSTALL_DIR}/standoff)
install(FILES ${STANDOFF_PYTHON_SOURCES} DESTINATION ${STANDOFF_PYTHON_INSTALL_DIR}/standoff)
list(TRANSFORM STANDOFF_RESOURCES PREPEND ${PROJECT_SOURCE_DIR}/ OUTPUT_VARIABLE resources)
list(TRANSFORM STANDOFF_SCENARIOS PREPEND ${PROJECT_SOURCE_DIR}/ OUTPUT_VARIABLE scenarios)
install(FILES ${resources} DESTINATION ${STANDOFF_PYTHON_INSTALL_DIR}/standoff/share/standoff)
install(FILES ${scenarios} DESTINATION ${STANDOFF_PYTHON_INSTALL_DIR}/standoff/share/standoff/config)

# The interpreter the module was built for: tests/python runs its tests with it.
set(STANDOFF_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "")
