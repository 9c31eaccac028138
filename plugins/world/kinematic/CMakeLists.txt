demir_add_plugin(kinematic SOURCES kinematic.cpp)
