# PSPLIB import: the .sm parser, the optimum table, the conversion to a demir run config, a
# converted instance run end to end, and `demir import psplib` on good and malformed files.
add_executable(test_psplib test_parser.cpp test_conversion.cpp test_run.cpp)
target_link_libraries(test_psplib PRIVATE demir_test_support demir_psplib GTest::gtest_main)
target_compile_definitions(test_psplib PRIVATE DEMIR_PSPLIB_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(test_psplib abstract work travel_time ideal gpr)
demir_warnings(test_psplib)
gtest_discover_tests(test_psplib)

add_test(NAME psplib_import_cli
         COMMAND demir_cli import psplib ${CMAKE_CURRENT_SOURCE_DIR}/data/j301_1.sm -o ${CMAKE_CURRENT_BINARY_DIR}/j301_1.yaml)
add_test(NAME psplib_import_cli_malformed
         COMMAND demir_cli import psplib ${CMAKE_CURRENT_SOURCE_DIR}/malformed/bad_successors.sm)
set_tests_properties(psplib_import_cli_malformed PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_successors.sm:20:[0-9]+: job 2 declares 3 successors but lists 2")

# The benchmark command on the first instance of data/, both policies, optimum found beside.
add_test(NAME psplib_bench_cli COMMAND demir_cli bench psplib ${CMAKE_CURRENT_SOURCE_DIR}/data --limit 1)
set_tests_properties(psplib_bench_cli PROPERTIES
  PASS_REGULAR_EXPRESSION "dptss +1/1 .*\ngreedy +1/1 .*\nmean makespan dptss / greedy: [0-9.]+")
add_test(NAME psplib_bench_cli_bad_dir COMMAND demir_cli bench psplib ${CMAKE_CURRENT_SOURCE_DIR}/no-such-dir)
set_tests_properties(psplib_bench_cli_bad_dir PROPERTIES PASS_REGULAR_EXPRESSION "not a directory")
