# The transport contract: one program, run once per transport plugin (tests/transport registers it).
add_executable(demir_transport_contract transport_contract.cpp)
target_link_libraries(demir_transport_contract PRIVATE demir::sdk GTest::gtest)
demir_warnings(demir_transport_contract)
install(TARGETS demir_transport_contract RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
