# The SPIN model of the auction and coalition protocol (docs/protocol.md, The model): an
# exhaustive safety search within the CI budgets, and the same search on the protocol before
# the fix of Finding 1, which must find the violation (so the check can fail).
find_program(DEMIR_SPIN spin)
set(model_flags -DLOSS=0 -DREORDER=1 -DRETX=1 -DSTATUSES=0 -DMAXAUC=1 -DCRASHES=0)
if(DEMIR_SPIN)
  add_test(NAME protocol_model.coalition COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check.sh ${model_flags})
  add_test(NAME protocol_model.catches_forgotten_declines
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check.sh ${model_flags} -DFORGET_DECLINES)
  set_tests_properties(protocol_model.catches_forgotten_declines PROPERTIES
    PASS_REGULAR_EXPRESSION "Error: assertion violated")
  set_tests_properties(protocol_model.coalition protocol_model.catches_forgotten_declines PROPERTIES
    LABELS protocol_model TIMEOUT 900)
else()
  add_test(NAME protocol_model.coalition COMMAND ${CMAKE_COMMAND} -E echo
           "SKIPPED: spin not found (apt-get install spin, or scripts/install-deps.sh)")
  set_tests_properties(protocol_model.coalition PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED" LABELS protocol_model)
endif()
