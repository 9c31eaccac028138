# Grid A* around known obstacles, and the region helpers the task types share.
add_executable(demir_planning_tests test_planner.cpp)
target_link_libraries(demir_planning_tests PRIVATE demir::demir GTest::gtest_main)
demir_warnings(demir_planning_tests)
gtest_discover_tests(demir_planning_tests TEST_PREFIX planning. PROPERTIES LABELS planning)
