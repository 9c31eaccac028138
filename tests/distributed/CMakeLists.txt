# Distributed mode (docs/distributed.md): the runner's agent endpoint seam, the control codec,
# and `demir world` / `demir agent` / `demir launch` as real processes over real tcp.
add_executable(test_distributed test_endpoint_seam.cpp test_control_codec.cpp test_lockstep.cpp test_failures.cpp
  test_strangers.cpp test_netns.cpp test_versions.cpp test_quiet.cpp)
target_link_libraries(test_distributed PRIVATE demir::demir demir_distributed demir_test_support
  nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(test_distributed PRIVATE ${CMAKE_SOURCE_DIR}/tests)
set(dist_work ${CMAKE_CURRENT_BINARY_DIR}/runs)
target_compile_definitions(test_distributed PRIVATE DEMIR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  DEMIR_SIM_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/sim/plugins" DEMIR_SIM_WORK_DIR="${dist_work}"
  DEMIR_DIST_WORK_DIR="${dist_work}" DEMIR_CLI="$<TARGET_FILE:demir_cli>")
demir_warnings(test_distributed)
add_dependencies(test_distributed demir_cli kinematic abstract box2d work push deliver travel_time time_to_reach
  time_to_transport ideal zmq_radio gpr)
gtest_discover_tests(test_distributed PROPERTIES TIMEOUT 120)
