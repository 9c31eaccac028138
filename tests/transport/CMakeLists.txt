find_package(cppzmq REQUIRED)

add_executable(test_radio_model test_radio_model.cpp)
target_link_libraries(test_radio_model PRIVATE demir::demir GTest::gtest_main)
demir_warnings(test_radio_model)
gtest_discover_tests(test_radio_model TEST_PREFIX transport.)

add_executable(test_zmq_radio test_zmq_radio.cpp)
target_link_libraries(test_zmq_radio PRIVATE demir::demir cppzmq GTest::gtest_main)
demir_warnings(test_zmq_radio)
add_dependencies(test_zmq_radio zmq_radio)
gtest_discover_tests(test_zmq_radio TEST_PREFIX transport.)

add_executable(test_ideal_paths test_ideal_paths.cpp)
target_link_libraries(test_ideal_paths PRIVATE demir::demir GTest::gtest_main)
demir_warnings(test_ideal_paths)
add_dependencies(test_ideal_paths ideal)
gtest_discover_tests(test_ideal_paths TEST_PREFIX transport.)

# The transport contract, once per shipped transport plugin (same naming as tests/contract).
foreach(id IN ITEMS ideal zmq_radio)
  add_dependencies(demir_transport_contract ${id})
  add_test(NAME contract.demir_transport_contract.${id}
           COMMAND demir_transport_contract --plugin ${id} --plugin-dir ${DEMIR_PLUGIN_BUILD_DIR})
  set_tests_properties(contract.demir_transport_contract.${id} PROPERTIES LABELS contract TIMEOUT 60)
endforeach()

# Every shipped config, twice with the same seed through `demir run`: byte-identical outputs.
# The examples' out-of-tree task types (patrol, recharge) are built here from their sources into a
# folder of their own (the installed-SDK test builds them the author's way).
set(shipped_plugin_dir ${CMAKE_CURRENT_BINARY_DIR}/example_plugins)
demir_add_plugin(patrol_example SOURCES ${PROJECT_SOURCE_DIR}/examples/patrol_task/patrol.cpp
                 OUTPUT_DIRECTORY ${shipped_plugin_dir} NO_INSTALL)
demir_add_plugin(recharge_example SOURCES ${PROJECT_SOURCE_DIR}/examples/recharge_task/recharge.cpp
                 OUTPUT_DIRECTORY ${shipped_plugin_dir} NO_INSTALL)
file(GLOB shipped_configs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/*.yaml ${PROJECT_SOURCE_DIR}/examples/*/config.yaml)
foreach(config IN LISTS shipped_configs)
  file(RELATIVE_PATH name ${PROJECT_SOURCE_DIR} ${config})
  string(REGEX REPLACE "[/.]" "_" name ${name})
  add_test(NAME transport.same_seed_same_run.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/same_seed_same_run.sh $<TARGET_FILE:demir_cli> ${config}
            ${CMAKE_CURRENT_BINARY_DIR}/same_seed/${name})
  set_tests_properties(transport.same_seed_same_run.${name} PROPERTIES TIMEOUT 120
    ENVIRONMENT "DEMIR_PLUGIN_PATH=${shipped_plugin_dir}")
endforeach()

# The shipped configs run on zmq_radio and give the same run as `ideal`.
add_executable(test_shipped_transport test_shipped_configs.cpp)
target_link_libraries(test_shipped_transport PRIVATE demir_test_support demir::demir GTest::gtest_main)
target_compile_definitions(test_shipped_transport PRIVATE DEMIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
demir_warnings(test_shipped_transport)
# Every plugin a shipped config names, so this target alone is enough to run it.
foreach(p IN ITEMS zmq_radio ideal gpr kinematic box2d work travel_time pickup deliver push inspect time_to_reach
                   time_to_transport patrol_example recharge_example)
  if(TARGET ${p})
    add_dependencies(test_shipped_transport ${p})
  endif()
endforeach()
gtest_discover_tests(test_shipped_transport TEST_PREFIX transport.
  PROPERTIES TIMEOUT 120 ENVIRONMENT "DEMIR_PLUGIN_PATH=${shipped_plugin_dir}")
