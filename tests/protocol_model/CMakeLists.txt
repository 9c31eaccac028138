# The SPIN model of the auction and coalition protocol (docs/protocol.md, The model): four
# exhaustive safety searches, each with one kind of fault within a small budget (the faults
# together give state spaces too large for CI; docs/protocol.md gives their numbers), and for
# each fault a mutation of the protocol that its search must catch, so every check can fail.
find_program(DEMIR_SPIN spin)
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check.sh)
# reordering across sender-receiver pairs and retransmissions, no loss, no crash
set(reorder_flags -DLOSS=0 -DREORDER=1 -DRETX=1 -DSTATUSES=0 -DMAXAUC=1 -DCRASHES=0 -DDUPS=0)
# one lost message, retransmissions
set(loss_flags -DLOSS=1 -DREORDER=0 -DRETX=1 -DSTATUSES=0 -DMAXAUC=1 -DCRASHES=0 -DDUPS=0)
# one robot crashes at any point
set(crash_flags -DLOSS=0 -DREORDER=0 -DRETX=0 -DSTATUSES=0 -DMAXAUC=1 -DCRASHES=1 -DDUPS=0)
# one message delivered twice (its copy after later ones), retransmissions, the receiver's
# (sender, seq) drop
set(dup_flags -DLOSS=0 -DREORDER=0 -DRETX=1 -DSTATUSES=0 -DMAXAUC=1 -DCRASHES=0 -DDUPS=1 -DTOP_ONLY)
if(DEMIR_SPIN)
  add_test(NAME protocol_model.coalition COMMAND bash ${check} ${reorder_flags})
  add_test(NAME protocol_model.loss COMMAND bash ${check} ${loss_flags})
  add_test(NAME protocol_model.crash COMMAND bash ${check} ${crash_flags})
  add_test(NAME protocol_model.duplicates COMMAND bash ${check} ${dup_flags})
  # The protocol before the fix of Finding 1 (declined awards forgotten).
  add_test(NAME protocol_model.catches_forgotten_declines COMMAND bash ${check} ${reorder_flags} -DFORGET_DECLINES)
  # A leader that keeps a member presumed failed (no stop, no restaffing): credits a crashed robot.
  add_test(NAME protocol_model.catches_kept_lost_member COMMAND bash ${check} ${crash_flags} -DKEEP_LOST_MEMBER)
  # Receivers that handle a copy again (no (sender, seq) drop, Beliefs::first_time).
  add_test(NAME protocol_model.catches_handled_copies COMMAND bash ${check} ${dup_flags} -DNO_DEDUP)
  set_tests_properties(protocol_model.catches_forgotten_declines protocol_model.catches_kept_lost_member
                       protocol_model.catches_handled_copies PROPERTIES
    PASS_REGULAR_EXPRESSION "Error: assertion violated")
  set_tests_properties(protocol_model.coalition protocol_model.loss protocol_model.crash protocol_model.duplicates
                       protocol_model.catches_forgotten_declines protocol_model.catches_kept_lost_member
                       protocol_model.catches_handled_copies PROPERTIES
    LABELS protocol_model TIMEOUT 900)
else()
  add_test(NAME protocol_model.coalition COMMAND ${CMAKE_COMMAND} -E echo
           "SKIPPED: spin not found (apt-get install spin, or scripts/install-deps.sh)")
  set_tests_properties(protocol_model.coalition PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED" LABELS protocol_model)
endif()
