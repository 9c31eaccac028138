demir_add_plugin(work SOURCES work.cpp)
