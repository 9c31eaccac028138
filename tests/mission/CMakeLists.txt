# The mission model on its own: the task DAG, its order and its refusals.
add_executable(test_mission test_mission_graph.cpp)
target_link_libraries(test_mission PRIVATE demir::demir GTest::gtest_main)
demir_warnings(test_mission)
gtest_discover_tests(test_mission)
