add_executable(test_core nearest_test.cpp id_index_test.cpp)
target_link_libraries(test_core PRIVATE demir::demir GTest::gtest_main)
demir_warnings(test_core)
gtest_discover_tests(test_core)
