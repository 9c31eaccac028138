demir_add_plugin(abstract SOURCES abstract.cpp)
