# Error paths of the real `demir` binary: every failure ends with its message and exit status,
# never a signal; nothing outside the run's folder is replaced; a faulty plugin is contained; a
# dead agent does not end a distributed run.
set(faulty_dir ${CMAKE_CURRENT_BINARY_DIR}/faulty_plugins)
foreach(kind task cost tiebreak transport world)
  demir_add_plugin(faulty_${kind} SOURCES faulty_plugins/faulty_${kind}.cpp OUTPUT_DIRECTORY ${faulty_dir} NO_INSTALL)
endforeach()

foreach(test exits_cleanly nothing_destroyed faulty_plugins dead_agent)
  add_test(NAME errorpaths.${test} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${test}.sh
    $<TARGET_FILE:demir_cli> ${faulty_dir} ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(errorpaths.${test} PROPERTIES LABELS errorpaths TIMEOUT 120)
endforeach()
