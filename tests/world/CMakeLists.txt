# Physics: the controllers on a trivial integrator and on the engines, and the world contract
# once per world plugin that exists in this build (same naming as tests/contract).
add_executable(demir_world_tests test_controllers.cpp test_robot_model.cpp test_engines.cpp)
target_link_libraries(demir_world_tests PRIVATE demir::demir GTest::gtest_main)
demir_warnings(demir_world_tests)
gtest_discover_tests(demir_world_tests TEST_PREFIX world. PROPERTIES LABELS world)

foreach(id IN ITEMS box2d ode kinematic abstract)
  if(TARGET ${id})
    add_test(NAME contract.demir_world_contract.${id}
             COMMAND demir_world_contract --plugin ${id} --plugin-dir ${DEMIR_PLUGIN_BUILD_DIR})
    set_tests_properties(contract.demir_world_contract.${id} PROPERTIES LABELS "contract;world" TIMEOUT 120)
    add_dependencies(demir_world_tests ${id} demir_world_contract)
  endif()
endforeach()
target_compile_definitions(demir_world_tests PRIVATE DEMIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
