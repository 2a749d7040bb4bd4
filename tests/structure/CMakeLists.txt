# The module graph (docs/architecture.md): a module includes only the headers of what it links.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME structure.include_rules
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/include_rules_test.py
                 ${PROJECT_SOURCE_DIR})
# The checker itself must be able to fail: it is run on a made-up tree with known violations.
add_test(NAME structure.include_rules_self_test
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/include_rules_test.py --self-test)
