# The Python package's tests (pytest, Debian python3-pytest), one ctest per file so that ctest -j
# runs them side by side; each imports the package as the build made it (build/python/) and runs
# real SUMO through it. standoff_program (conftest.py) is this build's executable.
file(GLOB python_tests RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS test_*.py)
foreach(file ${python_tests})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${STANDOFF_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  set_tests_properties(python.${name} PROPERTIES
    TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;STANDOFF_PROGRAM=$<TARGET_FILE:standoff>")
endforeach()
