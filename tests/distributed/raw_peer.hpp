#pragma once
// A hand-driven DEALER for the distributed tests: speaks (or mangles) the control protocol as
// an agent, a stranger or a forger would, over a real socket.
#include "dist_fixture.hpp"

#include <demir/config/run_config.hpp>
#include <demir/distributed/config_hash.hpp>
#include <demir/distributed/control_codec.hpp>
#include <demir/distributed/hello_proof.hpp>

#include <zmq.hpp>

#include <chrono>
#include <optional>
#include <string>

namespace demir::test {

namespace control = demir::control;

struct RawPeer {
  zmq::context_t ctx{1};
  zmq::socket_t s{ctx, zmq::socket_type::dealer};
  explicit RawPeer(const std::string& endpoint, const std::string& id = "intruder") {
    s.set(zmq::sockopt::linger, 0);
    s.set(zmq::sockopt::routing_id, id);
    s.connect(endpoint);
  }
  void send_raw(const std::string& bytes) { s.send(zmq::buffer(bytes), zmq::send_flags::none); }
  void send(const control::Frame& f) { send_raw(demir::distributed::encode(f)); }
  // The next message's bytes, undecoded, or nullopt after `ms` of silence.
  std::optional<std::string> next_bytes(int ms = 5000) {
    zmq::pollitem_t item{s.handle(), 0, ZMQ_POLLIN, 0};
    if (zmq::poll(&item, 1, std::chrono::milliseconds(ms)) <= 0) return std::nullopt;
    zmq::message_t m;
    (void)s.recv(m);
    return m.to_string();
  }
  std::optional<control::Frame> next(int ms = 5000) {
    const auto bytes = next_bytes(ms);
    if (!bytes) return std::nullopt;
    auto d = demir::distributed::decode(*bytes);
    return d ? std::move(d.frame) : std::nullopt;
  }
  // Hello as `robot`: the world's answer (a Challenge, or a Welcome refusing outright).
  std::optional<control::Frame> greet(const std::string& robot) {
    control::Frame f;
    f.mutable_hello()->set_robot(robot);
    send(f);
    return next();
  }
  // Hello as `robot`: the nonce of the world's Challenge, or nullopt when no Challenge came.
  std::optional<std::string> challenge(const std::string& robot) {
    auto c = greet(robot);
    if (!c || !c->has_challenge()) return std::nullopt;
    return c->challenge().nonce();
  }
  // The whole join (Hello, Challenge, Proof, Welcome) with `key` as the config digest.
  control::Welcome hello(const std::string& robot, const std::string& key) {
    auto c = greet(robot);
    if (!c || !c->has_challenge()) return c && c->has_welcome() ? c->welcome() : control::Welcome{};
    control::Frame p;
    p.mutable_proof()->set_mac(demir::distributed::hello_proof(key, c->challenge().nonce(), robot));
    send(p);
    auto w = next();
    return w && w->has_welcome() ? w->welcome() : control::Welcome{};
  }
};

// The config digest of warmup.yaml: what a peer holding the config files keys its proof with.
inline std::string warmup_hash() { return demir::distributed::config_digest(demir::load_run_config(kWarmup)); }

}  // namespace demir::test
