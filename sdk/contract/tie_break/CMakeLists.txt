add_executable(demir_tie_break_contract tie_break_contract.cpp)
target_link_libraries(demir_tie_break_contract PRIVATE demir::sdk GTest::gtest)
demir_warnings(demir_tie_break_contract)
install(TARGETS demir_tie_break_contract RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
