# The libraries first; the demir command links what its subcommands call.
add_subdirectory(distributed)  # demir world / agent / launch / keys
add_subdirectory(campaign)     # demir campaign
add_subdirectory(psplib)       # demir import psplib, demir bench psplib
add_subdirectory(cli)
