# demir_distributed: `demir world` / `demir agent` over a lockstep ZeroMQ control protocol
# (docs/distributed.md). ZeroMQ stays here, out of the kernel. Debian: libzmq3-dev cppzmq-dev.
# libsodium (Debian libsodium-dev, libzmq's own CURVE dependency): BLAKE2b and the CSPRNG of the
# join's challenge–response (hello_proof.hpp), with or without CURVE.
find_package(cppzmq REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(sodium REQUIRED IMPORTED_TARGET libsodium)

add_library(demir_distributed STATIC
  src/agent_client.cpp src/bind_exposure.cpp src/config_hash.cpp src/control_codec.cpp src/hello_proof.cpp
  src/log_limiter.cpp src/remote_agent.cpp src/run_report.cpp src/version_refusal.cpp src/world_server.cpp
  control.proto)
set_target_properties(demir_distributed PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(demir_distributed PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(demir_distributed PUBLIC demir::demir cppzmq protobuf::libprotobuf
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::sodium)
protobuf_generate(TARGET demir_distributed LANGUAGE cpp PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR}
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR})
demir_warnings(demir_distributed)

# CURVE security: key files, the curve config block, the ZAP handler (security/).
add_subdirectory(security)
target_link_libraries(demir_distributed PUBLIC demir_zmq_security)
