#include <demir/distributed/world_server.hpp>

#include "log_limiter.hpp"
#include "printable.hpp"
#include "version_refusal.hpp"

#include <demir/comms/frame.hpp>
#include <demir/comms/ipc_endpoint.hpp>
#include <demir/core/error.hpp>
#include <demir/distributed/hello_proof.hpp>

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
                                const WorldCurve* curve, const ZapAuthenticator* zap, std::size_t max_frame) {
  zmq::socket_t s(context, zmq::socket_type::router);
  s.set(zmq::sockopt::linger, 0);
  s.set(zmq::sockopt::maxmsgsize, static_cast<int64_t>(max_frame));
  s.set(zmq::sockopt::rcvhwm, kWorldRcvHwm);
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
    : options_(std::move(options)), context_(1), team_(options_.robots.begin(), options_.robots.end()),
      log_(std::make_unique<LogLimiter>("demir world")) {
  if (options_.curve) zap_ = std::make_unique<ZapAuthenticator>(context_, options_.curve->robots);
  stats_.curve = options_.curve.has_value();
  router_ = make_world_socket(context_, options_.bind, endpoint_, options_.curve ? &*options_.curve : nullptr, zap_.get(),
                              options_.max_frame);
}

WorldServer::~WorldServer() {
  router_.close();
  comms::remove_ipc_socket(options_.bind);  // the socket file this world bound, if ipc://
}

ControlStats& WorldServer::stats() {
  if (zap_) stats_.curve_refused = zap_->refused();
  stats_.log_lines_suppressed = log_->suppressed();
  return stats_;
}

void WorldServer::note(const std::string& line) { log_->note(line); }

void WorldServer::send(const std::string& connection, const control::Frame& frame) { send_bytes(connection, encode(frame)); }

void WorldServer::send_bytes(const std::string& connection, const std::string& bytes) {
  stats_.largest_frame_sent = std::max<std::uint64_t>(stats_.largest_frame_sent, bytes.size());
  router_.send(zmq::buffer(connection), zmq::send_flags::sndmore);
  router_.send(zmq::buffer(bytes), zmq::send_flags::none);
}

void WorldServer::welcome(const std::string& connection, const std::string& robot, const std::string& error) {
  control::Frame reply;
  reply.mutable_welcome()->set_accepted(error.empty());
  reply.mutable_welcome()->set_error(error);
  if (!error.empty()) {
    ++stats_.refused_hellos;
    note("refused an agent (connection " + printable(connection) + "): " + error);
  } else {
    conn_of_[robot] = connection;
    robot_of_[connection] = robot;
    if (!options_.quiet) std::fprintf(stderr, "demir world: robot %s joined\n", robot.c_str());
  }
  try {
    send(connection, reply);
  } catch (const zmq::error_t&) {
    // The peer left before its answer: nothing to tell it.
  }
}

void WorldServer::on_foreign_hello(const std::string& connection, std::uint32_t version) {
  ++stats_.refused_hellos;
  note("refused an agent (connection " + printable(connection) + "): " + version_mismatch(version));
  try {
    send_bytes(connection, encode_version_refusal(version));
  } catch (const zmq::error_t&) {
    // The peer left before its answer: nothing to tell it.
  }
}

// A Hello gets a Challenge, whatever robot it names: until a connection proves it holds the
// config, the world tells it nothing about the team or the run (docs/distributed.md, Joining).
void WorldServer::on_hello(const std::string& connection, const control::Hello& hello,
                           const std::optional<std::string>& key_owner) {
  std::string error;
  if (robot_of_.count(connection))
    error = "this connection already joined as '" + robot_of_.at(connection) + "'";
  else if (options_.curve && !(error = identity_error(key_owner, hello.robot())).empty())
    ++stats_.spoofed_hellos;
  else if (hello.robot().empty() || hello.robot().size() > comms::kMaxRobotIdSize)
    error = "a robot id must have 1 to " + std::to_string(comms::kMaxRobotIdSize) + " bytes";
  if (!error.empty()) {
    pending_.erase(connection);
    welcome(connection, "", error);
    return;
  }
  if (pending_.size() >= kMaxPendingJoins && !pending_.count(connection)) {
    auto oldest = pending_.begin();
    for (auto it = pending_.begin(); it != pending_.end(); ++it)
      if (it->second.order < oldest->second.order) oldest = it;
    pending_.erase(oldest);
  }
  Pending& p = pending_[connection];
  p = Pending{hello.robot(), make_nonce(), ++pending_order_};
  control::Frame challenge;
  challenge.mutable_challenge()->set_nonce(p.nonce);
  try {
    send(connection, challenge);
  } catch (const zmq::error_t&) {
    pending_.erase(connection);
  }
}

void WorldServer::on_proof(const std::string& connection, const control::Proof& proof) {
  if (robot_of_.count(connection)) {
    welcome(connection, "", "this connection already joined as '" + robot_of_.at(connection) + "'");
    return;
  }
  const auto it = pending_.find(connection);
  if (it == pending_.end()) {
    welcome(connection, "", "a Proof without a Challenge (send Hello first)");
    return;
  }
  const Pending p = std::move(it->second);
  pending_.erase(it);  // spent, right or wrong: one guess per Hello
  std::string error;
  if (!proof_matches(proof.mac(), options_.config_key, p.nonce, p.robot))
    error = "config mismatch (both sides need the same config and mission files)";
  else if (!team_.count(p.robot))
    error = "no robot '" + printable(p.robot) + "' in the world's team";
  else if (conn_of_.count(p.robot))
    error = "robot '" + p.robot + "' has already joined from another connection";
  else if (running_)
    error = "the run has begun without robot '" + p.robot + "'";
  welcome(connection, p.robot, error);
}

bool WorldServer::pump(long timeout_ms, Awaited* awaited) {
  log_->flush();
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
  for (std::size_t i = 1; i < parts.size(); ++i)
    stats_.largest_frame_received = std::max<std::uint64_t>(stats_.largest_frame_received, parts[i].size());
  if (parts.size() != 2) {
    ++stats_.malformed;
    note("dropped a control message of " + std::to_string(parts.size() - 1) + " parts from " + printable(connection) +
         " (expected one frame)");
    return true;
  }
  auto d = decode(parts[1].to_string_view(), options_.max_frame);
  if (!d) {
    if (const auto version = foreign_hello_version(parts[1].to_string_view(), options_.max_frame)) {
      on_foreign_hello(connection, *version);
      return true;
    }
    ++stats_.malformed;
    note("dropped a control frame from " + printable(connection) + ": " + d.error);
    return true;
  }
  auto& f = *d.frame;
  if (f.has_hello()) {
    on_hello(connection, f.hello(), user_id(parts[1]));
    return true;
  }
  if (f.has_proof()) {
    on_proof(connection, f.proof());
    return true;
  }
  if (!robot_of_.count(connection)) {
    ++stats_.unbound;
    note("dropped a control frame from " + printable(connection) + ", which has not joined as a robot");
    return true;
  }
  if (!f.has_reply()) {
    ++stats_.malformed;
    note("dropped a control frame from robot " + robot_of_.at(connection) + ": agents send only Hello, Proof and Reply");
    return true;
  }
  if (awaited && awaited->connection == connection && f.reply().seq() == awaited->seq && !awaited->reply) {
    awaited->reply = std::move(*f.mutable_reply());
    return true;
  }
  ++stats_.stale;
  note("dropped a reply from robot " + robot_of_.at(connection) + " to request " + std::to_string(f.reply().seq()) +
       ", which is not awaited");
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
  failure_.clear();
  request.set_seq(++seq_[robot]);
  control::Frame f;
  *f.mutable_request() = std::move(request);
  // The agent's socket would drop the connection on a frame above the limit: say why instead.
  const std::string bytes = encode(f);
  if (bytes.size() > options_.max_frame) {
    failure_ = "its request of " + std::to_string(bytes.size()) + " bytes is above the control frame limit of " +
               std::to_string(options_.max_frame);
    return std::nullopt;
  }
  try {
    send_bytes(c->second, bytes);
  } catch (const zmq::error_t&) {
    failure_ = "its connection is gone";
    return std::nullopt;  // EHOSTUNREACH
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
