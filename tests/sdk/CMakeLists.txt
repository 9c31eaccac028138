# The SDK as outside authors get it: install this build, build examples/{patrol,recharge}_task against the
# install alone, and run the installed programs on it. Needs the whole tree built (CI does).
add_test(NAME sdk.installed_example
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_installed_sdk.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/installed_example)
set_tests_properties(sdk.installed_example PROPERTIES LABELS sdk TIMEOUT 600 ENVIRONMENT "CMAKE=${CMAKE_COMMAND};CTEST=${CMAKE_CTEST_COMMAND}")

# docs/sdk.md quotes the example; every quote must still match its file.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME sdk.doc_quotes
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_quotes.py ${PROJECT_SOURCE_DIR}
          ${PROJECT_SOURCE_DIR}/docs/sdk.md)
set_tests_properties(sdk.doc_quotes PROPERTIES LABELS sdk)

# examples/warehouse is made of shipped plugins only: it must validate and be achieved.
add_test(NAME sdk.warehouse_example
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_warehouse_example.sh $<TARGET_FILE:demir_cli> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/warehouse)
set_tests_properties(sdk.warehouse_example PROPERTIES LABELS sdk TIMEOUT 300
  ENVIRONMENT "DEMIR_PLUGIN_PATH=${DEMIR_PLUGIN_BUILD_DIR}")

# The contract suites must be able to fail: run each of their tests on plugins built to break
# it (broken/), and require that very test to be reported failed.
set(broken_dir ${CMAKE_CURRENT_BINARY_DIR}/broken_plugins)
demir_add_plugin(contract_broken_task SOURCES broken/broken_task_type.cpp NO_INSTALL OUTPUT_DIRECTORY ${broken_dir})
demir_add_plugin(contract_broken_cost SOURCES broken/broken_cost_function.cpp NO_INSTALL OUTPUT_DIRECTORY ${broken_dir})
demir_add_plugin(contract_broken_restore SOURCES broken/broken_restore.cpp NO_INSTALL OUTPUT_DIRECTORY ${broken_dir})
demir_add_plugin(contract_broken_oversized_state SOURCES broken/broken_oversized_state.cpp NO_INSTALL
                 OUTPUT_DIRECTORY ${broken_dir})
demir_add_plugin(contract_broken_params SOURCES broken/broken_params.cpp NO_INSTALL OUTPUT_DIRECTORY ${broken_dir})
demir_add_plugin(contract_broken_world_needs SOURCES broken/broken_world_needs.cpp NO_INSTALL OUTPUT_DIRECTORY ${broken_dir})
function(sdk_contract_must_catch suite plugin case)
  add_test(NAME sdk.contract_catches.${case}
    COMMAND ${suite} --plugin ${plugin} --plugin-dir ${broken_dir} --plugin-dir ${DEMIR_PLUGIN_BUILD_DIR} ${ARGN}
            --gtest_filter=${case})
  set_tests_properties(sdk.contract_catches.${case} PROPERTIES LABELS sdk
    PASS_REGULAR_EXPRESSION "\\[  FAILED  \\] ${case} ")
endfunction()
set(broken_fixture --fixture ${CMAKE_CURRENT_SOURCE_DIR}/broken/broken_fixture.yaml)
foreach(case IN ITEMS RefusesEachInvalidTaskAtItsLocation RefusesUnknownParameters DefaultCostIsFiniteAndGrowsWithDistance
                      CoalitionAchievesTheValidTaskInTime FailsWhenItsObjectIsRemoved SavedStateIsDeterministic)
  sdk_contract_must_catch(demir_task_type_contract contract-broken-task TaskTypeContract.${case} ${broken_fixture})
endforeach()
# A restore() that says yes and takes up nothing, on a type that otherwise keeps the contract.
sdk_contract_must_catch(demir_task_type_contract contract-broken-restore TaskTypeContract.RestoredStateContinuesToCompletion
                        --fixture ${CMAKE_CURRENT_SOURCE_DIR}/broken/broken_restore_fixture.yaml)
# Needs space, declares it needs nothing: validation would let it run where it cannot succeed.
sdk_contract_must_catch(demir_task_type_contract contract-broken-world-needs TaskTypeContract.AchievedInAWorldWithOnlyWhatItNeeds
                        --fixture ${CMAKE_CURRENT_SOURCE_DIR}/broken/broken_world_needs_fixture.yaml)
# A state restore() takes up, but too long for a status message: no peer could resume from it.
add_test(NAME sdk.contract_catches.OversizedSavedState
  COMMAND demir_task_type_contract --plugin contract-broken-oversized-state --plugin-dir ${broken_dir}
          --plugin-dir ${DEMIR_PLUGIN_BUILD_DIR} --fixture ${CMAKE_CURRENT_SOURCE_DIR}/broken/broken_oversized_state_fixture.yaml
          --gtest_filter=TaskTypeContract.RestoredStateContinuesToCompletion)
set_tests_properties(sdk.contract_catches.OversizedSavedState PROPERTIES LABELS sdk
  PASS_REGULAR_EXPRESSION "too long for a status message.*\\[  FAILED  \\] TaskTypeContract.RestoredStateContinuesToCompletion ")
foreach(case IN ITEMS FiniteAndNonNegativeEverywhere NeverFallsFartherAway SameAnswerOnEveryRobot RefusesUnknownParameters)
  sdk_contract_must_catch(demir_cost_function_contract contract-broken-cost CostFunctionContract.${case})
endforeach()
# validate_params() weaker than the constructor: validate would pass what run refuses.
sdk_contract_must_catch(demir_cost_function_contract contract-broken-params CostFunctionParams.ValidateParamsRefusesWhatCreationRefuses)
sdk_contract_must_catch(demir_cost_function_contract contract-broken-cost CostFunctionParams.MisspeltKeyIsRefusedWithTheNearest)

# Bad input to a suite is reported, with the place in the fixture, not a crash.
add_test(NAME sdk.contract_malformed_fixture
  COMMAND demir_task_type_contract --plugin contract-broken-task --plugin-dir ${broken_dir}
          --fixture ${CMAKE_CURRENT_SOURCE_DIR}/broken/malformed_fixture.yaml)
set_tests_properties(sdk.contract_malformed_fixture PROPERTIES LABELS sdk
  PASS_REGULAR_EXPRESSION "malformed_fixture.yaml:4:[0-9]+: .*invalid")
add_test(NAME sdk.contract_needs_fixture COMMAND demir_task_type_contract --plugin contract-broken-task --plugin-dir ${broken_dir})
set_tests_properties(sdk.contract_needs_fixture PROPERTIES LABELS sdk PASS_REGULAR_EXPRESSION "needs --fixture FILE.yaml")

# Consumable capacity through the real agents, with examples/recharge_task's plugin built here
# against the tree (the installed build of it is sdk.installed_example's).
set(example_plugin_dir ${CMAKE_CURRENT_BINARY_DIR}/example_plugins)
demir_add_plugin(example_recharge SOURCES ${PROJECT_SOURCE_DIR}/examples/recharge_task/recharge.cpp NO_INSTALL
                 OUTPUT_DIRECTORY ${example_plugin_dir})
add_executable(test_capacity test_capacity.cpp)
target_link_libraries(test_capacity PRIVATE demir_test_support demir::demir GTest::gtest_main)
target_compile_definitions(test_capacity PRIVATE DEMIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DEMIR_EXAMPLE_PLUGIN_DIR="${example_plugin_dir}" DEMIR_CAPACITY_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/capacity")
demir_warnings(test_capacity)
add_dependencies(test_capacity example_recharge kinematic work travel_time ideal gpr)
gtest_discover_tests(test_capacity TEST_PREFIX sdk. PROPERTIES LABELS sdk)
add_test(NAME sdk.recharge_contract
  COMMAND demir_task_type_contract --plugin recharge --plugin-dir ${example_plugin_dir} --plugin-dir ${DEMIR_PLUGIN_BUILD_DIR}
          --fixture ${PROJECT_SOURCE_DIR}/examples/recharge_task/recharge_fixture.yaml)
set_tests_properties(sdk.recharge_contract PROPERTIES LABELS sdk)
