# The `demir` command. Each subcommand is one file under commands/ that registers itself.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(demir_cli ${cli_sources})
set_target_properties(demir_cli PROPERTIES OUTPUT_NAME demir)
target_include_directories(demir_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demir_cli PRIVATE demir::demir CLI11::CLI11 spdlog::spdlog fmt::fmt nlohmann_json::nlohmann_json)
demir_warnings(demir_cli)
install(TARGETS demir_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
