add_executable(test_selection
  test_paper_example.cpp
  test_slots.cpp
  test_policies.cpp
  test_properties.cpp)
target_link_libraries(test_selection PRIVATE demir::demir GTest::gtest_main)
demir_warnings(test_selection)
gtest_discover_tests(test_selection)
