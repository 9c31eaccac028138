#pragma once
// The agent process's end of the control protocol: connects a DEALER to the world, says Hello,
// and answers the world's lockstep requests with one agent::Agent, built from this process's
// own copy of the config and plugins, until Shutdown.
#include <demir/config/run_config.hpp>
#include <demir/plugin/loader.hpp>

#include "security/curve_socket.hpp"

#include <zmq.hpp>

#include <cstdint>
#include <string>

namespace demir::distributed {

struct AgentClientOptions {
  std::string robot;
  std::string connect;   // the world's endpoint
  double timeout{60.0};  // s of wall time without a word from the world before giving up
  std::optional<AgentCurve> curve;  // CURVE on: read_agent_curve(config.distributed, robot, --key)
};

struct AgentClientStats {
  std::uint64_t requests{0};
  std::uint64_t malformed{0};  // frames from the world refused and dropped
};

// Runs until the world says Shutdown (returns normally). Throws InputError for a robot not in
// the team or a Hello the world refused (exit 2), std::runtime_error when the world stays
// silent for `timeout` s.
AgentClientStats serve_agent(const RunConfig& config, const AgentClientOptions& options, PluginLoader& loader);

// The agent's DEALER: the one place an agent's control socket is made and connected (CURVE
// options go here). Its routing id is "<robot>#<pid>", unique per process, so that the world
// sees (and can refuse) a second agent for a robot instead of libzmq silently ignoring it.
zmq::socket_t make_agent_socket(zmq::context_t& context, const std::string& robot, const std::string& connect,
                                const AgentCurve* curve = nullptr);

}  // namespace demir::distributed
