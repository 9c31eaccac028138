# Every shipped plugin runs its kind's contract suite, exactly as an outside author would.
# demir_contract_test(<suite target> <plugin id> [suite arguments, e.g. --fixture FILE])
function(demir_contract_test suite id)
  add_test(NAME contract.${suite}.${id} COMMAND ${suite} --plugin ${id} --plugin-dir ${DEMIR_PLUGIN_BUILD_DIR} ${ARGN})
  set_tests_properties(contract.${suite}.${id} PROPERTIES LABELS contract)
endfunction()

demir_contract_test(demir_tie_break_contract gpr)

# Task types run on a fixture (sdk/include/demir/sdk/contract/task_fixture.hpp) in fixtures/;
# guarded, so a plugin not (yet) in the tree does not break the build.
if(TARGET work AND TARGET kinematic AND TARGET travel_time)
  demir_contract_test(demir_task_type_contract work --fixture ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/work.yaml)
endif()
if(TARGET travel_time)
  demir_contract_test(demir_cost_function_contract travel-time)
endif()
foreach(type IN ITEMS locate pickup deliver inspect)
  if(TARGET ${type} AND TARGET kinematic)
    demir_contract_test(demir_task_type_contract ${type} --fixture ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/${type}.yaml)
  endif()
endforeach()
if(TARGET push AND TARGET box2d)  # pushing needs contact physics
  demir_contract_test(demir_task_type_contract push --fixture ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/push.yaml)
endif()
if(TARGET clean_task AND TARGET kinematic)  # the plugin `clean`: its target cannot be named so in CMake
  demir_contract_test(demir_task_type_contract clean --fixture ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/clean.yaml)
endif()
# Cost functions tied to one kind of task query a fixture's task of that kind.
if(TARGET time_to_reach AND TARGET locate)
  demir_contract_test(demir_cost_function_contract time-to-reach --fixture ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/locate.yaml)
endif()
if(TARGET time_to_transport AND TARGET deliver)
  demir_contract_test(demir_cost_function_contract time-to-transport --fixture ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/deliver.yaml)
endif()
if(TARGET time_to_cover AND TARGET clean_task)
  demir_contract_test(demir_cost_function_contract time-to-cover --fixture ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/clean.yaml)
endif()
