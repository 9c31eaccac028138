add_executable(demir_cost_function_contract cost_function_contract.cpp)
# Exported: find_package(demir) gives demir::cost_function_contract for an author's own add_test().
set_target_properties(demir_cost_function_contract PROPERTIES EXPORT_NAME cost_function_contract)
target_link_libraries(demir_cost_function_contract PRIVATE demir::sdk GTest::gtest)
demir_warnings(demir_cost_function_contract)
install(TARGETS demir_cost_function_contract EXPORT demirTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
