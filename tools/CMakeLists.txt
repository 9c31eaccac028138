add_subdirectory(cli)
add_subdirectory(distributed)  # after cli: it links the world/agent/launch commands into demir_cli
add_subdirectory(campaign)     # after cli: it links `demir campaign`'s library into demir_cli
