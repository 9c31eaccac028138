demir_add_plugin(pickup SOURCES pickup.cpp)
