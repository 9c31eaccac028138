# Security of the distributed mode: the run config's `distributed:` section.
add_executable(test_security_config test_distributed_section.cpp)
target_link_libraries(test_security_config PRIVATE demir::demir GTest::gtest_main)
demir_warnings(test_security_config)
gtest_discover_tests(test_security_config)
