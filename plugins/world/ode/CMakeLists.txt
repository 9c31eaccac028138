# ODE world: 3D rigid bodies with gravity on a floor plane; friction is real contact friction.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode>=0.16)
demir_add_plugin(ode SOURCES ode_world.cpp LIBRARIES PkgConfig::ODE)
