# The runner end to end: real plugins (kinematic, abstract, work, travel-time, ideal, gpr), a
# scripted transport for contingencies, and a test-only task type whose reqno grows.
set(sim_plugin_dir ${CMAKE_CURRENT_BINARY_DIR}/plugins)
demir_add_plugin(test_grow SOURCES grow_task.cpp OUTPUT_DIRECTORY ${sim_plugin_dir} NO_INSTALL)

add_executable(test_sim test_end_to_end.cpp test_staffing_runs.cpp test_contingencies.cpp test_cli_run.cpp test_cancelled_auction.cpp test_join.cpp test_failures_config.cpp test_same_instant.cpp test_radio_grid.cpp test_failure_credit.cpp test_livelock.cpp
  test_partial_connectivity.cpp test_crashed_members.cpp test_recorders.cpp)
target_link_libraries(test_sim PRIVATE demir::demir demir_psplib demir_test_support GTest::gtest_main)
target_include_directories(test_sim PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(test_sim PRIVATE DEMIR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  DEMIR_SIM_PLUGIN_DIR="${sim_plugin_dir}" DEMIR_SIM_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs" DEMIR_CLI="$<TARGET_FILE:demir_cli>")
demir_warnings(test_sim)
# The plugins it loads by id must be built first.
add_dependencies(test_sim test_grow demir_cli kinematic abstract work travel_time ideal zmq_radio gpr)
gtest_discover_tests(test_sim)

# Linked with mimalloc (tools/cli), the command must really be served by it: linked after libc,
# it would not be, silently (`demir --version` checks where a malloc'd block lives).
get_property(cli_allocator GLOBAL PROPERTY demir_cli_allocator)
if(cli_allocator STREQUAL "mimalloc")
  add_test(NAME cli.VersionNamesTheAllocatorServingMalloc COMMAND demir_cli --version)
  set_tests_properties(cli.VersionNamesTheAllocatorServingMalloc PROPERTIES
    PASS_REGULAR_EXPRESSION "allocator: mimalloc [0-9]+\\.[0-9]+\\.[0-9]+\\)")
endif()

# The reliability sweep (docs/reliability.md): not a test, a tool the docs' table comes from.
add_executable(demir_radio_sweep radio_sweep.cpp)
target_link_libraries(demir_radio_sweep PRIVATE demir::demir demir_psplib demir_test_support)
target_include_directories(demir_radio_sweep PRIVATE ${CMAKE_SOURCE_DIR}/tests)
demir_warnings(demir_radio_sweep)
foreach(p IN ITEMS kinematic abstract box2d ode work pickup deliver push inspect locate clean travel_time time_to_reach
               time_to_transport zmq_radio gpr)
  if(TARGET ${p})
    add_dependencies(demir_radio_sweep ${p})
  endif()
endforeach()
# The sweep tool's command line: help, and bad input refused with exit 2 (never an exception).
add_test(NAME sim.radio_sweep_cli COMMAND bash -c "set -o pipefail; \
  $<TARGET_FILE:demir_radio_sweep> --help | grep '^usage: demir_radio_sweep' >/dev/null && \
  { $<TARGET_FILE:demir_radio_sweep> --seeds many x.yaml 2>&1; test $? -eq 2; } | grep -e \"--seeds 'many': expected a whole number\" >/dev/null && \
  { $<TARGET_FILE:demir_radio_sweep> --seeds 1 /nonexistent.yaml 2>&1; test $? -eq 2; } | grep '^demir_radio_sweep: .*nonexistent.yaml' >/dev/null")
