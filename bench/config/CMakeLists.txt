# Cost of reading configs safely: the guarded reader and full validation against plain yaml-cpp.
add_executable(bench_config config_bench.cpp)
target_link_libraries(bench_config PRIVATE demir::demir benchmark::benchmark_main)
demir_warnings(bench_config)
