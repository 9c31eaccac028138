# The SDK as outside authors get it: install this build, build examples/patrol_task against the
# install alone, and run the installed programs on it. Needs the whole tree built (CI does).
add_test(NAME sdk.installed_example
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installed_sdk_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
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
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/warehouse_example_test.sh $<TARGET_FILE:demir_cli> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/warehouse)
set_tests_properties(sdk.warehouse_example PROPERTIES LABELS sdk TIMEOUT 300
  ENVIRONMENT "DEMIR_PLUGIN_PATH=${DEMIR_PLUGIN_BUILD_DIR}")
