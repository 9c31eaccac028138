# The Table I task types and cost functions: loading, relinfo validation, executions driven on
# the world plugins that exist in this build (box2d cases skip at run time without it).
add_executable(demir_task_tests test_validation.cpp test_costs.cpp test_execution.cpp test_search.cpp)
target_link_libraries(demir_task_tests PRIVATE demir::demir GTest::gtest_main)
demir_warnings(demir_task_tests)
foreach(p IN ITEMS work locate pickup deliver push clean_task inspect time_to_reach time_to_transport time_to_cover kinematic box2d ode)
  if(TARGET ${p})
    add_dependencies(demir_task_tests ${p})
  endif()
endforeach()
gtest_discover_tests(demir_task_tests TEST_PREFIX tasks. PROPERTIES LABELS tasks)
