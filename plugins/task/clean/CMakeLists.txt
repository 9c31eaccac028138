# 'clean' is a reserved CMake target name; the plugin id is still 'clean'.
demir_add_plugin(clean_task SOURCES clean.cpp)
