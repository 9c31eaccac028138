add_executable(test_agent test_negotiator.cpp test_leader_left.cpp test_storm_rules.cpp test_beliefs.cpp test_achieved_window.cpp
                          test_message_ids.cpp test_backoff.cpp test_announce_answers.cpp
                          test_failure_detector.cpp test_lossy_negotiation.cpp test_relayer.cpp test_takeover.cpp)
target_link_libraries(test_agent PRIVATE demir::demir GTest::gtest_main)
demir_warnings(test_agent)
gtest_discover_tests(test_agent)
