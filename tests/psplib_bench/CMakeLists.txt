# `demir bench psplib` end to end on five small j30 instances (the bounded CI version of the
# 480-instance benchmark in docs/performance.md): output well formed, every run achieved, and
# every makespan a feasible schedule's (never below the proven optimum). No timing asserts.
add_test(NAME psplib_bench_five
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_five.sh $<TARGET_FILE:demir_cli>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/j30 ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(psplib_bench_five PROPERTIES TIMEOUT 120)
