# The `demir` command. Each subcommand is one file under commands/ that registers itself.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(demir_cli ${cli_sources})
set_target_properties(demir_cli PROPERTIES OUTPUT_NAME demir)
target_include_directories(demir_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# What the subcommands call: the kernel, the distributed mode (world, agent, launch, keys) and the
# campaign; the CLI itself only parses, calls and prints.
target_link_libraries(demir_cli PRIVATE demir::demir demir_distributed demir_zmq_security demir_campaign demir_psplib CLI11::CLI11
  spdlog::spdlog fmt::fmt nlohmann_json::nlohmann_json)
demir_warnings(demir_cli)
# The process's allocator: mimalloc when found. Runs allocate per message (protobuf decoding,
# beliefs' strings); mimalloc takes ~10 % off the PSPLIB bench (docs/performance.md, Allocator).
# Linked into the executable, it serves the whole process, plugins included; `demir --version`
# says which allocator serves malloc. -DDEMIR_MIMALLOC=OFF keeps the system's.
option(DEMIR_MIMALLOC "Link the demir command with mimalloc when found" ON)
if(DEMIR_MIMALLOC)
  find_package(mimalloc CONFIG QUIET)
  if(mimalloc_FOUND)
    target_link_libraries(demir_cli PRIVATE mimalloc)
    target_compile_definitions(demir_cli PRIVATE DEMIR_WITH_MIMALLOC)
    set_property(GLOBAL PROPERTY demir_cli_allocator mimalloc)
  else()
    message(STATUS "demir: mimalloc not found (libmimalloc-dev); the demir command uses the system allocator")
  endif()
endif()
install(TARGETS demir_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
