add_executable(bench_planning planning_bench.cpp)
target_link_libraries(bench_planning PRIVATE demir::demir benchmark::benchmark_main)
demir_warnings(bench_planning)
