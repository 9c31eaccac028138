#include <demir/distributed/remote_agent.hpp>

#include <demir/comms/printable_id.hpp>
#include <demir/protocol/codec.hpp>

#include <cmath>
#include <cstdio>

namespace demir::distributed {

void RemoteAgent::die(double now, const std::string& reason) {
  if (dead_) return;
  dead_ = true;
  char at[48];
  std::snprintf(at, sizeof at, "at t = %.3f s: ", now);
  why_ = at + reason;
  busy_ = false;
  server_.stats().dead.push_back({robot_, now, reason});
  std::fprintf(stderr, "demir world: agent of robot %s is dead at t = %.3f s (%s): its robot stands still from now on\n",
               robot_.c_str(), now, reason.c_str());
}

bool RemoteAgent::call(double now, control::Request request, agent::Outbox& out, control::Reply* reply_out) {
  if (dead_) return false;
  auto reply = server_.request(robot_, std::move(request));
  if (!reply) {
    die(now, server_.failure().empty() ? "no answer within the request timeout" : server_.failure());
    return false;
  }
  if (!reply->error().empty()) {
    die(now, "it reported: " + reply->error());
    return false;
  }
  auto& stats = server_.stats();
  for (const auto& o : reply->messages()) {
    auto d = protocol::decode(o.payload());
    if (!d) {
      ++stats.bad_payloads;
      server_.note("dropped a message from robot " + robot_ + "'s outbox: " + d.error);
      continue;
    }
    if (d.message->sender != robot_) {
      ++stats.spoofed;
      server_.note("dropped a message from robot " + robot_ + "'s outbox that claims sender '" +
                   comms::printable(d.message->sender, 64) + "'");
      continue;
    }
    out.messages.push_back({o.to(), std::move(*d.message)});
  }
  for (const auto& e : reply->events()) out.events.push_back(from_proto(e));
  out.decision_us.insert(out.decision_us.end(), reply->decision_us().begin(), reply->decision_us().end());
  busy_ = reply->busy();
  wants_step_ = reply->wants_step();
  if (reply_out) *reply_out = std::move(*reply);
  return true;
}

void RemoteAgent::start(const agent::AgentSetup& setup) {
  control::Request r;
  to_proto(setup.spec.start.value_or(Pose2{}), *r.mutable_start()->mutable_start());
  r.mutable_start()->set_spatial(setup.spatial);
  r.mutable_start()->set_delivery_delay(setup.delivery_delay);
  r.mutable_start()->set_seed(setup.seed);
  if (std::isfinite(setup.radio_range)) r.mutable_start()->set_radio_range(setup.radio_range);
  agent::Outbox ignored;
  call(0.0, std::move(r), ignored);
}

RobotCommand RemoteAgent::step(double now, double dt, const RobotState& state, agent::Outbox& out) {
  server_.pace(now);
  control::Request r;
  r.mutable_step()->set_now(now);
  r.mutable_step()->set_dt(dt);
  to_proto(state, *r.mutable_step()->mutable_state());
  control::Reply reply;
  if (!call(now, std::move(r), out, &reply)) return RobotCommand{};
  return from_proto(reply.command());
}

void RemoteAgent::receive(double now, const agent::Inbox& inbox, agent::Outbox& out) {
  control::Request r;
  r.mutable_receive()->set_now(now);
  for (const auto& d : inbox) r.mutable_receive()->add_inbox(protocol::encode(*d.message));
  call(now, std::move(r), out);
}

void RemoteAgent::quiet(double now, agent::Outbox& out) {
  control::Request r;
  r.mutable_quiet()->set_now(now);
  call(now, std::move(r), out);
}

sim::AgentFactory remote_agents(WorldServer& server) {
  return [&server](agent::AgentSetup setup) -> std::unique_ptr<sim::AgentEndpoint> {
    auto e = std::make_unique<RemoteAgent>(server, setup.spec.id);
    e->start(setup);
    return e;
  };
}

}  // namespace demir::distributed
