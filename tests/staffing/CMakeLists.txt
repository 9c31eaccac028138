# The staffing module against brute force, and the run-time reqno rule.
add_executable(test_staffing test_staffing.cpp test_reqno_rule.cpp)
target_link_libraries(test_staffing PRIVATE demir::demir GTest::gtest_main)
demir_warnings(test_staffing)
gtest_discover_tests(test_staffing)
