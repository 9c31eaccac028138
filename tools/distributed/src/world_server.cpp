#include <demir/distributed/world_server.hpp>

#include "printable.hpp"

#include <demir/comms/ipc_endpoint.hpp>
#include <demir/core/error.hpp>

#include <algorithm>
#include <cstdio>

namespace demir::distributed {

namespace {

using Clock = std::chrono::steady_clock;

long ms_left(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return std::max(0L, static_cast<long>(left));
}

Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

}  // namespace

zmq::socket_t make_world_socket(zmq::context_t& context, const std::string& bind, std::string& endpoint,
                                const WorldCurve* curve, const ZapAuthenticator* zap) {
  zmq::socket_t s(context, zmq::socket_type::router);
  s.set(zmq::sockopt::linger, 0);
  // A send to an agent whose connection is gone fails at once instead of vanishing.
  s.set(zmq::sockopt::router_mandatory, 1);
  if (curve) apply_server(s, *curve, *zap);
  if (const auto refusal = comms::ipc_bind_refusal(bind); !refusal.empty())
    throw InputError("cannot bind the world's control socket to " + refusal);
  try {
    s.bind(bind);
  } catch (const zmq::error_t& e) {
    throw InputError("cannot bind the world's control socket to '" + bind + "': " + e.what());
  }
  endpoint = s.get(zmq::sockopt::last_endpoint);
  return s;
}

WorldServer::WorldServer(WorldServerOptions options)
    : options_(std::move(options)), context_(1), team_(options_.robots.begin(), options_.robots.end()) {
  if (options_.curve) zap_ = std::make_unique<ZapAuthenticator>(context_, options_.curve->robots);
  stats_.curve = options_.curve.has_value();
  router_ = make_world_socket(context_, options_.bind, endpoint_, options_.curve ? &*options_.curve : nullptr, zap_.get());
}

WorldServer::~WorldServer() {
  router_.close();
  comms::remove_ipc_socket(options_.bind);  // the socket file this world bound, if ipc://
}

void WorldServer::send(const std::string& connection, const control::Frame& frame) {
  const std::string bytes = encode(frame);
  router_.send(zmq::buffer(connection), zmq::send_flags::sndmore);
  router_.send(zmq::buffer(bytes), zmq::send_flags::none);
}

void WorldServer::on_hello(const std::string& connection, const control::Hello& hello,
                           const std::optional<std::string>& key_owner) {
  std::string error;
  if (robot_of_.count(connection))
    error = "this connection already joined as '" + robot_of_.at(connection) + "'";
  else if (options_.curve && !(error = identity_error(key_owner, hello.robot())).empty())
    ++stats_.spoofed_hellos;
  else if (!team_.count(hello.robot()))
    error = "no robot '" + printable(hello.robot()) + "' in the world's team";
  else if (conn_of_.count(hello.robot()))
    error = "robot '" + hello.robot() + "' has already joined from another connection";
  else if (running_)
    error = "the run has begun without robot '" + hello.robot() + "'";
  else if (hello.config_hash() != options_.config_hash)
    error = "config mismatch: the world's config hash is " + options_.config_hash + ", robot '" + hello.robot() +
            "' has " + printable(hello.config_hash()) + " (both sides need the same config and mission files)";
  control::Frame reply;
  reply.mutable_welcome()->set_accepted(error.empty());
  reply.mutable_welcome()->set_error(error);
  if (!error.empty()) {
    ++stats_.refused_hellos;
    std::fprintf(stderr, "demir world: refused an agent (connection %s): %s\n", printable(connection).c_str(),
                 error.c_str());
  } else {
    conn_of_[hello.robot()] = connection;
    robot_of_[connection] = hello.robot();
    std::fprintf(stderr, "demir world: robot %s joined\n", hello.robot().c_str());
  }
  try {
    send(connection, reply);
  } catch (const zmq::error_t&) {
    // The peer left before its answer: nothing to tell it.
  }
}

bool WorldServer::pump(long timeout_ms, Awaited* awaited) {
  zmq::pollitem_t item{router_.handle(), 0, ZMQ_POLLIN, 0};
  if (zmq::poll(&item, 1, std::chrono::milliseconds(timeout_ms)) <= 0) return false;
  std::vector<zmq::message_t> parts;
  do {
    zmq::message_t m;
    if (!router_.recv(m, zmq::recv_flags::dontwait)) break;
    parts.push_back(std::move(m));
  } while (parts.back().more());
  if (parts.empty()) return false;
  const std::string connection = parts.front().to_string();
  if (parts.size() != 2) {
    ++stats_.malformed;
    std::fprintf(stderr, "demir world: dropped a control message of %zu parts from %s (expected one frame)\n",
                 parts.size() - 1, printable(connection).c_str());
    return true;
  }
  auto d = decode(parts[1].to_string_view(), options_.max_frame);
  if (!d) {
    ++stats_.malformed;
    std::fprintf(stderr, "demir world: dropped a control frame from %s: %s\n", printable(connection).c_str(),
                 d.error.c_str());
    return true;
  }
  auto& f = *d.frame;
  if (f.has_hello()) {
    on_hello(connection, f.hello(), user_id(parts[1]));
    return true;
  }
  if (!robot_of_.count(connection)) {
    ++stats_.unbound;
    std::fprintf(stderr, "demir world: dropped a control frame from %s, which has not joined as a robot\n",
                 printable(connection).c_str());
    return true;
  }
  if (!f.has_reply()) {
    ++stats_.malformed;
    std::fprintf(stderr, "demir world: dropped a control frame from robot %s: agents send only Hello and Reply\n",
                 robot_of_.at(connection).c_str());
    return true;
  }
  if (awaited && awaited->connection == connection && f.reply().seq() == awaited->seq && !awaited->reply) {
    awaited->reply = std::move(*f.mutable_reply());
    return true;
  }
  ++stats_.stale;
  std::fprintf(stderr, "demir world: dropped a reply from robot %s to request %llu, which is not awaited\n",
               robot_of_.at(connection).c_str(), static_cast<unsigned long long>(f.reply().seq()));
  return true;
}

void WorldServer::wait_for_agents(double timeout) {
  const auto deadline = after(timeout);
  while (conn_of_.size() < team_.size()) {
    const long left = ms_left(deadline);
    if (left == 0) break;
    pump(std::min(left, 100L), nullptr);
  }
  if (conn_of_.size() < team_.size()) {
    std::string missing;
    for (const auto& r : options_.robots)
      if (!conn_of_.count(r)) missing += (missing.empty() ? "" : ", ") + r;
    const std::size_t refused = zap_ ? zap_->refused() : 0;
    throw InputError("no agent joined for robot(s) " + missing + " within " + std::to_string(timeout) +
                     " s at " + endpoint_ + " (start one with: demir agent CONFIG --robot ID --connect " + endpoint_ +
                     ")" + (refused ? "; " + std::to_string(refused) + " CURVE handshake(s) refused: a key not in distributed.curve" : ""));
  }
  running_ = true;
}

std::optional<control::Reply> WorldServer::request(const std::string& robot, control::Request request) {
  const auto c = conn_of_.find(robot);
  if (c == conn_of_.end()) return std::nullopt;
  request.set_seq(++seq_[robot]);
  control::Frame f;
  *f.mutable_request() = std::move(request);
  try {
    send(c->second, f);
  } catch (const zmq::error_t&) {
    return std::nullopt;  // EHOSTUNREACH: its connection is gone
  }
  Awaited awaited{c->second, seq_[robot], std::nullopt};
  const auto deadline = after(options_.request_timeout);
  while (!awaited.reply) {
    const long left = ms_left(deadline);
    if (left == 0) break;
    pump(left, &awaited);
  }
  return std::move(awaited.reply);
}

void WorldServer::pace(double now) {
  if (!(options_.realtime_factor > 0)) return;
  if (!wall_start_) wall_start_ = Clock::now();
  const auto due = *wall_start_ + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(now / options_.realtime_factor));
  // Answer Hellos (refusals) while waiting rather than sleeping blind.
  while (Clock::now() < due) pump(std::max(1L, ms_left(due)), nullptr);
}

void WorldServer::shutdown(const std::string& reason) {
  router_.set(zmq::sockopt::linger, 2000);  // let the Shutdowns out before the socket closes
  control::Frame f;
  f.mutable_request()->mutable_shutdown()->set_reason(reason);
  for (const auto& [robot, connection] : conn_of_) {
    f.mutable_request()->set_seq(++seq_[robot]);
    try {
      send(connection, f);
    } catch (const zmq::error_t&) {
    }
  }
}

}  // namespace demir::distributed
