add_subdirectory(cli)
add_subdirectory(distributed)  # after cli: it links the world/agent/launch commands into demir_cli
