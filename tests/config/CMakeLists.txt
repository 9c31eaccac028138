# Config and mission loading. The test-only plugins land in this build folder, never in the
# main plugin folder, and the tests point a PluginLoader at it.
set(test_plugin_dir ${CMAKE_CURRENT_BINARY_DIR}/plugins)
demir_add_plugin(test_config_probe SOURCES probe_task_type.cpp OUTPUT_DIRECTORY ${test_plugin_dir} NO_INSTALL)
demir_add_plugin(test_config_probe_cost SOURCES probe_cost_function.cpp OUTPUT_DIRECTORY ${test_plugin_dir} NO_INSTALL)

add_executable(test_config
  test_safe_yaml.cpp test_mission_file.cpp test_run_config.cpp test_staffing.cpp test_plugin_validation.cpp
  test_shipped_files.cpp test_mangled_input.cpp test_plugin_params.cpp test_world_compatibility.cpp)
target_link_libraries(test_config PRIVATE demir::demir GTest::gtest_main)
target_compile_definitions(test_config PRIVATE
  DEMIR_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  DEMIR_TEST_PLUGIN_DIR="${test_plugin_dir}"
  DEMIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_config test_config_probe test_config_probe_cost)
# The shipped examples are validated against the real plugins that exist.
foreach(p IN ITEMS work travel_time kinematic ideal gpr zmq_radio abstract box2d deliver push time_to_transport)
  if(TARGET ${p})
    add_dependencies(test_config ${p})
  endif()
endforeach()
demir_warnings(test_config)
# PRE_TEST: the shipped files are listed when ctest runs, so a new example is tested at once.
gtest_discover_tests(test_config DISCOVERY_MODE PRE_TEST)

# `demir validate` end to end, against the real plugins of the build tree.
add_test(NAME config.validate_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_validate_cli.sh
  $<TARGET_FILE:demir_cli> ${DEMIR_PLUGIN_BUILD_DIR} ${PROJECT_SOURCE_DIR})

# validate equals run on plugin parameters and world/task combinations (data/bad_params).
add_test(NAME config.validate_equals_run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_validate_equals_run.sh
  $<TARGET_FILE:demir_cli> ${DEMIR_PLUGIN_BUILD_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/validate_equals_run)
set_tests_properties(config.validate_equals_run PROPERTIES TIMEOUT 300)
