cmake_minimum_required(VERSION 3.25)
project(demir_recharge_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(demir 0.1 REQUIRED)

demir_add_plugin(recharge SOURCES recharge.cpp)

# The installed contract suite, on this plugin, as a CTest test.
enable_testing()
add_test(NAME recharge.contract
  COMMAND demir::task_type_contract --plugin recharge --plugin-dir ${CMAKE_BINARY_DIR}/plugins
          --fixture ${CMAKE_CURRENT_SOURCE_DIR}/recharge_fixture.yaml)
