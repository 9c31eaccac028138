# CURVE security for the distributed mode (docs/distributed.md, "Security"): key files, the
# `distributed.curve` config block, the ZAP handler and the socket options. A static PIC library
# so the distributed tools and the CLI (`demir keys`) link it; libzmq with libsodium (Debian
# libzmq3-dev, cppzmq-dev). The kernel never links it.
if(NOT TARGET cppzmq)
  find_package(cppzmq REQUIRED)
endif()
if(NOT TARGET spdlog::spdlog)
  find_package(spdlog REQUIRED)
endif()
add_library(demir_zmq_security STATIC curve_key.cpp curve_config.cpp key_files.cpp zap_authenticator.cpp curve_socket.cpp)
set_target_properties(demir_zmq_security PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Included as "security/curve_key.hpp".
target_include_directories(demir_zmq_security PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(Threads REQUIRED)
target_link_libraries(demir_zmq_security PUBLIC demir::demir cppzmq PRIVATE spdlog::spdlog Threads::Threads)
demir_warnings(demir_zmq_security)

