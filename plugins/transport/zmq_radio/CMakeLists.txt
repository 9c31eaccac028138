# ZeroMQ radio transport: libzmq + cppzmq (Debian libzmq3-dev cppzmq-dev). The kernel never links ZeroMQ.
find_package(cppzmq REQUIRED)
if(NOT TARGET spdlog::spdlog)
  find_package(spdlog REQUIRED)
endif()
demir_add_plugin(zmq_radio SOURCES zmq_radio.cpp LIBRARIES cppzmq spdlog::spdlog)
