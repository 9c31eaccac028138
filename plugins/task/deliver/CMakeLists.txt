demir_add_plugin(deliver SOURCES deliver.cpp)
