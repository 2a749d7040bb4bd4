# The installed prefix on its own (tests/install/install_test.sh): a chase with video and figures
# from an unrelated folder, and a consumer project built with find_package(standoff).
add_test(NAME Install.PrefixRunsAChaseAndAConsumerLinksTracking
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/install_test.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(Install.PrefixRunsAChaseAndAConsumerLinksTracking PROPERTIES TIMEOUT 300)
