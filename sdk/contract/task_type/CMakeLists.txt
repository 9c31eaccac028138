add_executable(demir_task_type_contract task_type_contract.cpp)
# Exported: find_package(demir) gives demir::task_type_contract for an author's own add_test().
set_target_properties(demir_task_type_contract PROPERTIES EXPORT_NAME task_type_contract)
target_link_libraries(demir_task_type_contract PRIVATE demir::sdk GTest::gtest)
demir_warnings(demir_task_type_contract)
install(TARGETS demir_task_type_contract EXPORT demirTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
