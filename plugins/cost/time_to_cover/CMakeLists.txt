demir_add_plugin(time_to_cover SOURCES time_to_cover.cpp)
