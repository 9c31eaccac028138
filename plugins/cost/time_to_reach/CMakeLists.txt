demir_add_plugin(time_to_reach SOURCES time_to_reach.cpp)
