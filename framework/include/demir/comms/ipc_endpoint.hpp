#pragma once
// An ipc:// endpoint names a path in the file system, and binding it replaces whatever is there
// (ZeroMQ unlinks the path first). So a path that already
// exists is refused: whatever it is (a file, a folder, another run's socket), this run did not
// create it. Used by zmq_radio and the world's control socket.
#include <demir/core/export.hpp>

#include <string>

namespace demir::comms {

// Why `endpoint` must not be bound: "" when it may (not ipc://, or its path does not exist).
DEMIR_API std::string ipc_bind_refusal(const std::string& endpoint);

// After closing a socket bound at ipc:// `endpoint`: removes the socket file it leaves (ZeroMQ
// does not always), so the next run may bind there. Only a socket is removed; nothing for
// other endpoints.
DEMIR_API void remove_ipc_socket(const std::string& endpoint);

}  // namespace demir::comms
