#pragma once
// A ZAP handler (ZeroMQ RFC 27) for the world's context: it decides which CURVE clients may
// complete their handshake. A client whose public key belongs to a robot is accepted with
// User-Id = that robot's id (every message from it then carries the id as metadata, read with
// user_id()); any other client is refused before a single message of it reaches the world.
//
// It owns a REP socket bound to inproc://zeromq.zap.01 on the given context, serviced by its own
// thread (so handshakes complete while the world is busy stepping physics). Create it before the
// server socket binds: libzmq lets every CURVE client in when no handler is bound, which is why
// apply_server() asks for one.
#include "security/curve_key.hpp"

#include <zmq.hpp>

#include <atomic>
#include <cstddef>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>

namespace demir::distributed {

class ZapAuthenticator {
 public:
  // `robots`: robot id → public key. Throws std::runtime_error when another handler is already
  // bound on `context` (only one may be) or CURVE is unavailable.
  ZapAuthenticator(zmq::context_t& context, const std::map<std::string, CurveKey>& robots);
  ~ZapAuthenticator();
  ZapAuthenticator(const ZapAuthenticator&) = delete;
  ZapAuthenticator& operator=(const ZapAuthenticator&) = delete;

  // Handshakes accepted and refused so far. A refused client reconnects and is refused again,
  // so `refused` counts attempts, not clients.
  [[nodiscard]] std::size_t accepted() const { return accepted_.load(); }
  [[nodiscard]] std::size_t refused() const { return refused_.load(); }
  // The Z85 public keys refused so far (for the world's report of who was turned away).
  [[nodiscard]] std::set<std::string> refused_keys() const;

 private:
  void serve();
  // One request's frames → the reply's status code and user id.
  std::pair<std::string, std::string> decide(const std::vector<zmq::message_t>& request);

  zmq::socket_t socket_;
  std::map<std::string, std::string> owners_;  // public key (32 bytes) → robot id
  std::atomic<bool> stop_{false};
  std::atomic<std::size_t> accepted_{0};
  std::atomic<std::size_t> refused_{0};
  mutable std::mutex mutex_;
  std::set<std::string> refused_keys_;
  std::thread thread_;
};

}  // namespace demir::distributed
