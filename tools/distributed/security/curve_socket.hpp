#pragma once
// CURVE on the distributed mode's sockets: the world's ROUTER is the server, each agent's DEALER
// a client. Set these before bind()/connect().
#include "security/curve_config.hpp"
#include "security/zap_authenticator.hpp"

#include <zmq.hpp>

#include <optional>
#include <string>

namespace demir::distributed {

// The world's ROUTER: CURVE server with the world's secret key. `zap` must be the handler of
// the socket's context; requiring it here means a server can never run without one (libzmq would
// then accept any client key).
void apply_server(zmq::socket_t& socket, const WorldCurve& curve, const ZapAuthenticator& zap);

// An agent's DEALER: CURVE client of the world whose public key is `server_public`.
void apply_client(zmq::socket_t& socket, const CurveKey& server_public, const CurveKey& client_secret,
                  const CurveKey& client_public);
inline void apply_client(zmq::socket_t& socket, const AgentCurve& curve) {
  apply_client(socket, curve.world_public, curve.own.secret_key, curve.own.public_key);
}

// The User-Id the ZAP handler gave the connection a message came on (the robot id its key
// belongs to), or nullopt on a connection without one (CURVE off). For a ROUTER, pass a
// content part: the routing-id part is made by the ROUTER and carries no metadata.
[[nodiscard]] std::optional<std::string> user_id(const zmq::message_t& message);

// The world's identity check when CURVE is on: "" when a frame claiming robot `claimed` came on a
// connection whose key belongs to it (`key_owner` = user_id() of the frame), else why it is
// refused (the caller counts it as spoofed).
[[nodiscard]] std::string identity_error(const std::optional<std::string>& key_owner, const std::string& claimed);

}  // namespace demir::distributed
