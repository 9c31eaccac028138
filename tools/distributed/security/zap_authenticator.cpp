// ZAP (RFC 27) for CURVE: accept the robots' public keys, name the connection by robot id.
#include "security/zap_authenticator.hpp"

#include <spdlog/spdlog.h>
#include <zmq_addon.hpp>

#include <stdexcept>

namespace demir::distributed {

namespace {

constexpr const char* kZapEndpoint = "inproc://zeromq.zap.01";
constexpr std::chrono::milliseconds kPollPeriod{50};  // how soon the destructor's stop is seen

std::string text(const zmq::message_t& m) { return m.to_string(); }

}  // namespace

ZapAuthenticator::ZapAuthenticator(zmq::context_t& context, const std::map<std::string, CurveKey>& robots)
    : socket_(context, zmq::socket_type::rep) {
  if (!curve_available())
    throw std::runtime_error("this libzmq was built without CURVE support (libsodium); cannot authenticate clients");
  for (const auto& [id, key] : robots) owners_[key.binary()] = id;
  socket_.set(zmq::sockopt::linger, 0);
  try {
    socket_.bind(kZapEndpoint);
  } catch (const zmq::error_t& e) {
    if (e.num() == EADDRINUSE)
      throw std::runtime_error("a ZAP handler is already bound on this ZeroMQ context (only one may be)");
    throw;
  }
  thread_ = std::thread([this] { serve(); });
}

ZapAuthenticator::~ZapAuthenticator() {
  stop_ = true;
  thread_.join();
}

std::set<std::string> ZapAuthenticator::refused_keys() const {
  std::lock_guard lock(mutex_);
  return refused_keys_;
}

std::pair<std::string, std::string> ZapAuthenticator::decide(const std::vector<zmq::message_t>& request) {
  // [version, request id, domain, address, routing id, mechanism, credentials...]
  const std::string address = request.size() > 3 ? text(request[3]) : "?";
  if (request.size() == 7 && text(request[5]) == "CURVE" && request[6].size() == 32) {
    const auto it = owners_.find(text(request[6]));
    if (it != owners_.end()) {
      ++accepted_;
      return {"200", it->second};
    }
    CurveKey key;
    std::copy_n(static_cast<const std::uint8_t*>(request[6].data()), 32, key.bytes.begin());
    bool first = false;
    {
      std::lock_guard lock(mutex_);
      first = refused_keys_.insert(key.z85()).second;
    }
    // Refused clients retry every reconnect interval: one line per key, not per attempt.
    if (first) spdlog::warn("refused a CURVE client from {}: public key {} is not a robot's", address, key.z85());
  } else {
    const std::string mech = request.size() > 5 ? text(request[5]) : "?";
    spdlog::warn("refused a client from {}: mechanism {} is not CURVE with one 32-byte key", address, mech);
  }
  ++refused_;
  return {"400", ""};
}

void ZapAuthenticator::serve() {
  try {
    while (!stop_) {
      zmq::pollitem_t item{socket_.handle(), 0, ZMQ_POLLIN, 0};
      if (zmq::poll(&item, 1, kPollPeriod) == 0) continue;
      std::vector<zmq::message_t> request;
      if (!zmq::recv_multipart(socket_, std::back_inserter(request), zmq::recv_flags::dontwait)) continue;
      const bool versioned = request.size() >= 2 && text(request[0]) == "1.0";
      const auto [status, user] = versioned ? decide(request) : std::pair<std::string, std::string>{"500", ""};
      if (!versioned) ++refused_;
      std::vector<zmq::const_buffer> reply{zmq::str_buffer("1.0"),
                                           request.size() >= 2 ? zmq::buffer(request[1].data(), request[1].size())
                                                               : zmq::const_buffer{},
                                           zmq::buffer(status),
                                           zmq::buffer(std::string_view(status == "200" ? "OK" : "refused")),
                                           zmq::buffer(user),
                                           zmq::const_buffer{}};
      zmq::send_multipart(socket_, reply);
    }
  } catch (const zmq::error_t& e) {
    // The context is being terminated: nothing is left to authenticate.
    if (e.num() != ETERM) spdlog::error("ZAP handler stopped: {}", e.what());
  }
}

}  // namespace demir::distributed
