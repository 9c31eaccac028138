# An out-of-tree demir plugin: everything it needs comes from the installed package.
cmake_minimum_required(VERSION 3.25)
project(demir_patrol_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(demir 0.1 REQUIRED)

demir_add_plugin(patrol SOURCES patrol.cpp)

# The installed contract suite, on this plugin, as a CTest test.
enable_testing()
add_test(NAME patrol.contract
  COMMAND demir::task_type_contract --plugin patrol --plugin-dir ${CMAKE_BINARY_DIR}/plugins
          --fixture ${CMAKE_CURRENT_SOURCE_DIR}/patrol_fixture.yaml)
