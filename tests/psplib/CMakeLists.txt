# PSPLIB import: the .sm parser, the optimum table, the conversion to a demir run config.
add_executable(test_psplib test_parser.cpp test_conversion.cpp)
target_link_libraries(test_psplib PRIVATE demir::demir GTest::gtest_main)
target_compile_definitions(test_psplib PRIVATE DEMIR_PSPLIB_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
demir_warnings(test_psplib)
gtest_discover_tests(test_psplib)
