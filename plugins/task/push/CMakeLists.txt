demir_add_plugin(push SOURCES push.cpp)
