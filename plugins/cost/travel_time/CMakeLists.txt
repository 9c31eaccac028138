demir_add_plugin(travel_time SOURCES travel_time.cpp)
