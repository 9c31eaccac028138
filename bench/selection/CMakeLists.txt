add_executable(bench_selection selection_bench.cpp)
target_link_libraries(bench_selection PRIVATE demir::demir benchmark::benchmark_main)
demir_warnings(bench_selection)
