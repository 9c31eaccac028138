# Security of the distributed mode: the `distributed:` section, CURVE keys and config, the ZAP
# handler over real tcp loopback sockets.
add_executable(test_security_config test_distributed_section.cpp)
target_link_libraries(test_security_config PRIVATE demir::demir GTest::gtest_main)
demir_warnings(test_security_config)
gtest_discover_tests(test_security_config)

# tools/distributed/CMakeLists.txt adds the library; this covers a tree where it is not yet.
if(NOT TARGET demir_zmq_security)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tools/distributed/security ${CMAKE_BINARY_DIR}/tools/distributed/security)
endif()
add_executable(test_security test_curve_key.cpp test_curve_config.cpp test_zap.cpp)
target_link_libraries(test_security PRIVATE demir_zmq_security GTest::gtest_main)
demir_warnings(test_security)
gtest_discover_tests(test_security)

# `demir keys generate` as a user runs it.
add_executable(test_security_cli test_keys_cli.cpp)
target_link_libraries(test_security_cli PRIVATE demir_zmq_security GTest::gtest_main)
target_compile_definitions(test_security_cli PRIVATE DEMIR_CLI="$<TARGET_FILE:demir_cli>" DEMIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_security_cli demir_cli)
demir_warnings(test_security_cli)
gtest_discover_tests(test_security_cli)

# `demir world` and `demir agent` with CURVE, as real processes over real tcp (reuses
# tests/distributed's child-process helpers).
add_executable(test_security_e2e test_curve_e2e.cpp)
target_link_libraries(test_security_e2e PRIVATE demir_zmq_security nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(test_security_e2e PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(test_security_e2e PRIVATE DEMIR_CLI="$<TARGET_FILE:demir_cli>" DEMIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DEMIR_DIST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_dependencies(test_security_e2e demir_cli kinematic zmq_radio work travel_time gpr)
demir_warnings(test_security_e2e)
gtest_discover_tests(test_security_e2e PROPERTIES TIMEOUT 120)
