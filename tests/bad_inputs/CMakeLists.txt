# The bad-input corpus (README.md here): every case through the real `demir` binary, refused
# with exit 2 and one FILE:LINE:COLUMN line, the same from `demir validate` and `demir run`.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME bad_inputs.corpus
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_bad_inputs.py
          $<TARGET_FILE:demir_cli> ${DEMIR_PLUGIN_BUILD_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
# Each command has its own bound in the runner; this bounds the whole corpus.
set_tests_properties(bad_inputs.corpus PROPERTIES TIMEOUT 300)
