add_executable(bench_scaling scaling_bench.cpp)
target_link_libraries(bench_scaling PRIVATE demir::demir benchmark::benchmark_main)
demir_warnings(bench_scaling)
add_dependencies(bench_scaling abstract work travel_time ideal gpr)
