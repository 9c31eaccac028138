add_executable(protocol_codec_test test_codec.cpp)
target_link_libraries(protocol_codec_test PRIVATE demir::demir Boost::headers GTest::gtest_main)
demir_warnings(protocol_codec_test)
gtest_discover_tests(protocol_codec_test)
