#include <demir/distributed/agent_client.hpp>

#include "log_limiter.hpp"
#include "printable.hpp"

#include <demir/core/error.hpp>
#include <demir/distributed/config_hash.hpp>
#include <demir/distributed/control_codec.hpp>
#include <demir/distributed/hello_proof.hpp>
#include <demir/protocol/codec.hpp>
#include <demir/sim/agent_setup.hpp>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <unistd.h>

namespace demir::distributed {

namespace {

std::string team_list(const Team& team) {
  std::string s;
  for (const auto& r : team.robots) s += (s.empty() ? "" : ", ") + r.id;
  return s;
}

void fill(control::Reply& reply, agent::Outbox& out, const agent::Agent& agent) {
  for (const auto& m : out.messages) {
    auto* o = reply.add_messages();
    o->set_to(m.to);
    o->set_payload(protocol::encode(m.message));
  }
  for (const auto& e : out.events) to_proto(e, *reply.add_events());
  for (double d : out.decision_us) reply.add_decision_us(d);
  reply.set_busy(agent.busy());
  reply.set_wants_step(agent.wants_step());
  out = {};
}

}  // namespace

zmq::socket_t make_agent_socket(zmq::context_t& context, const std::string& robot, const std::string& connect,
                                const AgentCurve* curve) {
  zmq::socket_t s(context, zmq::socket_type::dealer);
  s.set(zmq::sockopt::linger, 1000);
  // The world is a peer too: a frame header above the limit drops the connection unread.
  s.set(zmq::sockopt::maxmsgsize, static_cast<int64_t>(kMaxControlFrameBytes));
  s.set(zmq::sockopt::routing_id, robot + "#" + std::to_string(::getpid()));
  if (curve) apply_client(s, *curve);
  try {
    s.connect(connect);
  } catch (const zmq::error_t& e) {
    throw InputError("cannot connect to the world at '" + connect + "': " + e.what());
  }
  return s;
}

AgentClientStats serve_agent(const RunConfig& config, const AgentClientOptions& options, PluginLoader& loader) {
  const RobotSpec* spec = config.team.find(options.robot);
  if (!spec)
    throw InputError("no robot '" + options.robot + "' in the team of " + config.source_file + " (robots: " +
                     team_list(config.team) + ")");
  const RobotSpec me = *spec;
  // Plugins before joining: a config this process cannot run is refused before the world waits on it.
  auto plugins = sim::load_task_plugins(config, loader);
  sim::load_tie_break(config, loader, plugins);

  zmq::context_t context(1);
  zmq::socket_t dealer = make_agent_socket(context, options.robot, options.connect, options.curve ? &*options.curve : nullptr);
  const auto timeout = std::chrono::milliseconds(static_cast<long>(options.timeout * 1000));
  AgentClientStats stats;

  LogLimiter log("demir agent " + me.id);
  // A DEALER whose connection was refused (a CURVE key not in the set) has no pipe, and libzmq
  // never reconnects it: an unbounded send would block forever (libzmq #2329).
  dealer.set(zmq::sockopt::sndtimeo, static_cast<int>(std::min<long>(timeout.count(), INT_MAX)));
  auto send_bytes = [&](const std::string& bytes) {
    if (!dealer.send(zmq::buffer(bytes), zmq::send_flags::none))
      throw std::runtime_error("could not send to the world at " + options.connect + " within " +
                               std::to_string(options.timeout) + " s (not listening, or it refused our key)");
  };
  auto send = [&](const control::Frame& f) { send_bytes(encode(f)); };
  // The next well-formed frame from the world, or nullopt after `timeout` of silence.
  auto next = [&]() -> std::optional<control::Frame> {
    auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
      log.flush();
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
      zmq::pollitem_t item{dealer.handle(), 0, ZMQ_POLLIN, 0};
      if (zmq::poll(&item, 1, left) <= 0) continue;
      std::vector<zmq::message_t> parts;
      do {
        zmq::message_t m;
        if (!dealer.recv(m, zmq::recv_flags::dontwait)) break;
        parts.push_back(std::move(m));
      } while (parts.back().more());
      if (parts.size() != 1) {
        ++stats.malformed;
        log.note("dropped a control message of " + std::to_string(parts.size()) + " parts");
        continue;
      }
      auto d = decode(parts[0].to_string_view());
      if (!d) {
        ++stats.malformed;
        log.note("dropped a control frame: " + d.error);
        continue;
      }
      return std::move(d.frame);
    }
  };

  // The join (hello_proof.hpp): Hello, the world's Challenge, our Proof, its Welcome.
  const std::string key = config_digest(config);
  control::Frame hello;
  hello.mutable_hello()->set_robot(me.id);
  send(hello);
  auto no_answer = [&] {
    return std::runtime_error("no answer from the world at " + options.connect + " within " +
                              std::to_string(options.timeout) + " s");
  };
  std::optional<control::Frame> f;
  // Nothing but a Challenge (or a refusal) may come before Welcome.
  while ((f = next()) && !f->has_challenge() && !f->has_welcome()) ++stats.malformed;
  if (!f) throw no_answer();
  if (f->has_challenge()) {
    control::Frame proof;
    proof.mutable_proof()->set_mac(hello_proof(key, f->challenge().nonce(), me.id));
    send(proof);
    while ((f = next()) && !f->has_welcome()) ++stats.malformed;
    if (!f) throw no_answer();
  }
  if (!f->welcome().accepted()) throw InputError("the world refused robot " + me.id + ": " + f->welcome().error());
  std::fprintf(stderr, "demir agent %s: joined the world at %s\n", me.id.c_str(), options.connect.c_str());

  std::unique_ptr<agent::Agent> agent;
  agent::Outbox out;
  while (true) {
    f = next();
    if (!f) throw std::runtime_error("the world at " + options.connect + " said nothing for " +
                                     std::to_string(options.timeout) + " s; giving up");
    if (!f->has_request()) {
      ++stats.malformed;
      log.note("dropped a control frame that is not a request");
      continue;
    }
    const auto& req = f->request();
    ++stats.requests;
    if (req.has_shutdown()) {
      std::fprintf(stderr, "demir agent %s: shutdown (%s)\n", me.id.c_str(), req.shutdown().reason().c_str());
      return stats;
    }
    control::Frame rf;
    auto& reply = *rf.mutable_reply();
    reply.set_seq(req.seq());
    if (req.has_start()) {
      auto setup = sim::make_agent_setup(config, plugins, me, from_proto(req.start().start()), req.start().spatial(),
                                         req.start().delivery_delay(),
                                         req.start().radio_range() > 0 ? req.start().radio_range()
                                                                       : std::numeric_limits<double>::infinity());
      setup.seed = req.start().seed();  // the world's, which a --seed of its own may have set
      agent = std::make_unique<agent::Agent>(std::move(setup));
      reply.set_busy(false);
    } else if (!agent) {
      reply.set_error("request before Start");
    } else if (req.has_step()) {
      const auto cmd = agent->step(req.step().now(), req.step().dt(), from_proto(req.step().state()), out);
      to_proto(cmd, *reply.mutable_command());
      fill(reply, out, *agent);
    } else if (req.has_receive()) {
      std::vector<protocol::Message> inbox;
      for (const auto& bytes : req.receive().inbox()) {
        auto d = protocol::decode(bytes);
        if (d) inbox.push_back(std::move(*d.message));
        else log.note("dropped an inbox message: " + d.error);
      }
      agent->receive(req.receive().now(), inbox, out);
      fill(reply, out, *agent);
    } else if (req.has_quiet()) {
      agent->quiet(req.quiet().now(), out);
      fill(reply, out, *agent);
    } else {
      reply.set_error("unknown request");
    }
    // Over the limit, the world's socket would drop the connection: tell it why instead.
    const std::string bytes = encode(rf);
    if (bytes.size() > kMaxControlFrameBytes) {
      control::Frame too_big;
      too_big.mutable_reply()->set_seq(req.seq());
      too_big.mutable_reply()->set_error("its reply of " + std::to_string(bytes.size()) +
                                         " bytes is above the control frame limit of " +
                                         std::to_string(kMaxControlFrameBytes));
      send(too_big);
      continue;
    }
    send_bytes(bytes);
  }
}

}  // namespace demir::distributed
