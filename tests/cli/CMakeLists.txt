add_test(NAME cli.commands COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh
  $<TARGET_FILE:demir_cli> ${DEMIR_PLUGIN_BUILD_DIR} ${PROJECT_SOURCE_DIR})
