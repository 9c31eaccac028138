# The paper's scenarios end to end through the runner (configs/paper_fig*.yaml).
add_executable(demir_scenario_tests test_paper_scenarios.cpp test_issue14_cases.cpp test_half_range.cpp)
target_link_libraries(demir_scenario_tests PRIVATE demir_test_support demir::demir GTest::gtest_main)
target_compile_definitions(demir_scenario_tests PRIVATE DEMIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DEMIR_SCENARIO_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
demir_warnings(demir_scenario_tests)
foreach(p IN ITEMS pickup deliver push inspect work time_to_reach time_to_transport travel_time box2d ode kinematic ideal zmq_radio gpr)
  if(TARGET ${p})
    add_dependencies(demir_scenario_tests ${p})
  endif()
endforeach()
gtest_discover_tests(demir_scenario_tests TEST_PREFIX scenarios. PROPERTIES LABELS scenarios TIMEOUT 120)
