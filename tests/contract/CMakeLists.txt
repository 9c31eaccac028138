# Every shipped plugin runs its kind's contract suite, exactly as an outside author would.
# demir_contract_test(<suite target> <plugin id>)
function(demir_contract_test suite id)
  add_test(NAME contract.${suite}.${id} COMMAND ${suite} --plugin ${id} --plugin-dir ${DEMIR_PLUGIN_BUILD_DIR})
  set_tests_properties(contract.${suite}.${id} PROPERTIES LABELS contract)
endfunction()

demir_contract_test(demir_tie_break_contract gpr)
