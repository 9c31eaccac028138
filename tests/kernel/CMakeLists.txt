# The kernel must not include or link Box2D, ODE or ZeroMQ.
add_test(NAME kernel.engine_free
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_kernel_purity.sh ${PROJECT_SOURCE_DIR}/framework $<TARGET_FILE:demir>)
# The check itself must be able to fail: run it on a tree that includes an engine header.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/impure/src/bad.cpp "#include <box2d/box2d.h>\n")
add_test(NAME kernel.engine_free_check_detects_violation
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_kernel_purity.sh ${CMAKE_CURRENT_BINARY_DIR}/impure $<TARGET_FILE:demir>)
set_tests_properties(kernel.engine_free_check_detects_violation PROPERTIES WILL_FAIL TRUE)
