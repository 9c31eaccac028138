# Real-time factor of the Box2D and ODE world plugins, each against a raw loop of the same
# engine stepping the same bodies without demir, in the same run.
find_package(box2d 2.4 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode>=0.16)
add_executable(bench_world world_bench.cpp)
target_link_libraries(bench_world PRIVATE demir::demir benchmark::benchmark box2d::box2d PkgConfig::ODE)
demir_warnings(bench_world)
add_dependencies(bench_world box2d ode)
