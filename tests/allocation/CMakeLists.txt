# Resuming a task from the state its previous coalition saved (docs/allocation.md, Resuming a
# task): the wire field, one agent's trust rules message by message, and whole runs where the
# executing robot fails mid-task.
add_executable(test_allocation_resume test_saved_state_wire.cpp test_saved_state_text.cpp test_resume_rules.cpp
                                      test_resume_end_to_end.cpp)
target_link_libraries(test_allocation_resume PRIVATE demir::demir demir_test_support GTest::gtest_main)
target_include_directories(test_allocation_resume PRIVATE ${CMAKE_SOURCE_DIR}/tests)
# sim/sim_fixture.hpp's settings: plugins from the build's own plugin folder.
target_compile_definitions(test_allocation_resume PRIVATE DEMIR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  DEMIR_SIM_PLUGIN_DIR="${DEMIR_PLUGIN_BUILD_DIR}" DEMIR_SIM_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
demir_warnings(test_allocation_resume)
add_dependencies(test_allocation_resume abstract kinematic work travel_time ideal gpr)
gtest_discover_tests(test_allocation_resume TEST_PREFIX allocation. PROPERTIES LABELS allocation)
