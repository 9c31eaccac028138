# Helpers shared by the test suites (the run-invariant checker itself is in the kernel, demir/check/).
add_library(demir_test_support STATIC checked_run.cpp radio_conditions.cpp world_context.cpp)
target_include_directories(demir_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(demir_test_support PUBLIC demir::demir GTest::gtest PRIVATE nlohmann_json::nlohmann_json)
demir_warnings(demir_test_support)

add_executable(test_invariants test_invariants.cpp)
target_link_libraries(test_invariants PRIVATE demir_test_support GTest::gtest_main)
demir_warnings(test_invariants)
gtest_discover_tests(test_invariants)

add_executable(test_run_windows test_run_windows.cpp)
target_link_libraries(test_run_windows PRIVATE demir_test_support GTest::gtest_main)
demir_warnings(test_run_windows)
gtest_discover_tests(test_run_windows)
