demir_add_plugin(locate SOURCES locate.cpp)
