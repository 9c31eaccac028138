# demir campaign: the generator, the time bound, the oracle, a checked run and the report
# (gtest), and the command itself: a bounded campaign that must be clean, bad input, and a
# failing run reproduced from its folder (test_campaign.sh).
add_executable(test_campaign test_generator.cpp test_oracle.cpp test_checked_run.cpp)
target_link_libraries(test_campaign PRIVATE demir_campaign GTest::gtest_main)
demir_warnings(test_campaign)
add_dependencies(test_campaign abstract kinematic box2d work travel_time ideal zmq_radio gpr)
gtest_discover_tests(test_campaign)

foreach(mode cli ci)
  add_test(NAME campaign.${mode} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign.sh $<TARGET_FILE:demir_cli>
    ${DEMIR_PLUGIN_BUILD_DIR} ${mode})
  set_tests_properties(campaign.${mode} PROPERTIES TIMEOUT 400)
endforeach()
