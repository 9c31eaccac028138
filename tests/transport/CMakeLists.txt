find_package(cppzmq REQUIRED)

add_executable(test_radio_model radio_model_test.cpp)
target_link_libraries(test_radio_model PRIVATE demir::demir GTest::gtest_main)
demir_warnings(test_radio_model)
gtest_discover_tests(test_radio_model TEST_PREFIX transport.)

add_executable(test_zmq_radio zmq_radio_test.cpp)
target_link_libraries(test_zmq_radio PRIVATE demir::demir cppzmq GTest::gtest_main)
demir_warnings(test_zmq_radio)
add_dependencies(test_zmq_radio zmq_radio)
gtest_discover_tests(test_zmq_radio TEST_PREFIX transport.)

# The transport contract, once per shipped transport plugin (same naming as tests/contract).
foreach(id IN ITEMS ideal zmq_radio)
  add_dependencies(demir_transport_contract ${id})
  add_test(NAME contract.demir_transport_contract.${id}
           COMMAND demir_transport_contract --plugin ${id} --plugin-dir ${DEMIR_PLUGIN_BUILD_DIR})
  set_tests_properties(contract.demir_transport_contract.${id} PROPERTIES LABELS contract TIMEOUT 60)
endforeach()
