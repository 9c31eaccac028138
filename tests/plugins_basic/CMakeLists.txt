# The simple plugins (kinematic, abstract, work, travel-time) driven through the loader.
add_executable(test_plugins_basic test_kinematic.cpp test_abstract.cpp test_work.cpp test_travel_time.cpp test_readmes.cpp)
target_link_libraries(test_plugins_basic PRIVATE demir_test_support demir::demir GTest::gtest_main)
add_dependencies(test_plugins_basic kinematic abstract work travel_time)
target_compile_definitions(test_plugins_basic PRIVATE DEMIR_PLUGINS_DIR="${PROJECT_SOURCE_DIR}/plugins")
demir_warnings(test_plugins_basic)
gtest_discover_tests(test_plugins_basic)
