demir_add_plugin(ideal SOURCES ideal.cpp)
