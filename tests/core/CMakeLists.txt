add_executable(test_core test_nearest.cpp test_id_index.cpp)
target_link_libraries(test_core PRIVATE demir::demir GTest::gtest_main)
demir_warnings(test_core)
gtest_discover_tests(test_core)
