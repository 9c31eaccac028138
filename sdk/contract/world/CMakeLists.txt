# The world contract suite: one program, any world plugin by id. CTest registers it per plugin
# in tests/world (plugins are defined after the SDK, so their targets are known only there).
add_executable(demir_world_contract world_contract.cpp)
target_link_libraries(demir_world_contract PRIVATE demir::sdk GTest::gtest)
demir_warnings(demir_world_contract)
install(TARGETS demir_world_contract RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
