// CURVE socket options for the world's ROUTER (server) and the agents' DEALERs (clients).
#include "security/curve_socket.hpp"

namespace demir::distributed {

void apply_server(zmq::socket_t& socket, const WorldCurve& curve, const ZapAuthenticator& /*zap*/) {
  socket.set(zmq::sockopt::curve_server, true);
  socket.set(zmq::sockopt::curve_secretkey, zmq::buffer(curve.world.secret_key.bytes));
}

void apply_client(zmq::socket_t& socket, const CurveKey& server_public, const CurveKey& client_secret,
                  const CurveKey& client_public) {
  socket.set(zmq::sockopt::curve_serverkey, zmq::buffer(server_public.bytes));
  socket.set(zmq::sockopt::curve_publickey, zmq::buffer(client_public.bytes));
  socket.set(zmq::sockopt::curve_secretkey, zmq::buffer(client_secret.bytes));
}

std::optional<std::string> user_id(const zmq::message_t& message) {
  // zmq_msg_gets fails (EINVAL) when the property is absent; cppzmq's gets() would throw.
  const char* v = zmq_msg_gets(message.handle(), "User-Id");
  if (v == nullptr || *v == '\0') return std::nullopt;
  return std::string(v);
}

std::string identity_error(const std::optional<std::string>& key_owner, const std::string& claimed) {
  if (key_owner == claimed) return "";
  return "robot '" + claimed + "' claimed, but this connection's CURVE key is " +
         (key_owner ? "robot '" + *key_owner + "''s" : std::string("no robot's"));
}

}  // namespace demir::distributed
