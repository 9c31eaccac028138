demir_add_plugin(gpr SOURCES gpr.cpp)
