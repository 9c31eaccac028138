#pragma once
// The world's end of the control protocol: one ZeroMQ ROUTER that agent processes join (Hello →
// Challenge → Proof → Welcome, hello_proof.hpp) and that sends each robot's agent its lockstep
// requests, waiting for the matching Reply with a wall-clock timeout. Anything a peer sends that
// is not the awaited reply is counted in stats() and dropped, with rate-limited log lines: the
// world never crashes on, waits for, or buffers without bound for a bad peer.
#include <demir/distributed/control_codec.hpp>
#include <demir/distributed/control_stats.hpp>

#include "security/curve_socket.hpp"

#include <zmq.hpp>

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace demir::distributed {

class LogLimiter;

// Open challenges the world keeps at most: strangers that say Hello and never prove anything
// cannot grow it further (the oldest is forgotten). Far above any team's simultaneous joins.
inline constexpr std::size_t kMaxPendingJoins = 256;
// Messages the world's ROUTER queues per connection before it stops reading that connection
// (backpressure, nothing dropped): lockstep keeps at most one reply in flight per agent, so
// this bounds what one peer can make the world hold to about kWorldRcvHwm control frames.
inline constexpr int kWorldRcvHwm = 8;

struct WorldServerOptions {
  std::string bind{"tcp://127.0.0.1:0"};  // port 0: the OS picks one (see endpoint())
  std::vector<std::string> robots;        // the team
  std::string config_key;                 // config_digest(): agents must prove they hold the same
  double request_timeout{5.0};            // s of wall time an agent has to answer a request
  std::size_t max_frame{kMaxControlFrameBytes};
  double realtime_factor{0.0};            // > 0: simulated time runs at most this many times wall time
  std::optional<WorldCurve> curve;        // CURVE on: read_world_curve(config.distributed, team)
  bool quiet{false};                      // no "robot X joined" lines; what peers did wrong is still logged
};

class WorldServer {
 public:
  // Throws InputError when the endpoint cannot be bound.
  explicit WorldServer(WorldServerOptions options);
  ~WorldServer();
  WorldServer(const WorldServer&) = delete;
  WorldServer& operator=(const WorldServer&) = delete;

  // The endpoint agents connect to, with the port the OS chose (tcp://127.0.0.1:45123).
  [[nodiscard]] const std::string& endpoint() const { return endpoint_; }

  // Answers Hellos until every robot's agent has joined. Throws InputError naming the robots
  // still missing after `timeout` s of wall time.
  void wait_for_agents(double timeout);
  [[nodiscard]] bool joined(const std::string& robot) const { return conn_of_.count(robot) > 0; }

  // Sends `request` to the robot's agent (seq is set here) and returns its Reply, or nullopt
  // when the agent did not answer within the request timeout or cannot be reached. Also
  // answers (refuses) late Hellos meanwhile.
  std::optional<control::Reply> request(const std::string& robot, control::Request request);

  // With a realtime factor, sleeps until wall time catches up with simulated time `now`.
  void pace(double now);

  // Shutdown to every joined agent (fire and forget).
  void shutdown(const std::string& reason);

  [[nodiscard]] ControlStats& stats();

  // Logs a line a peer caused (rate-limited: log_limiter.hpp).
  void note(const std::string& line);

  // Why the last request() returned nullopt ("" = no answer in time).
  [[nodiscard]] const std::string& failure() const { return failure_; }

 private:
  struct Awaited {
    std::string connection;
    std::uint64_t seq{0};
    std::optional<control::Reply> reply;
  };
  // Reads one message if one arrives within `timeout_ms` and handles it.
  bool pump(long timeout_ms, Awaited* awaited);
  // `key_owner`: the robot the connection's CURVE key belongs to (its User-Id), when CURVE is on.
  void on_hello(const std::string& connection, const control::Hello& hello, const std::optional<std::string>& key_owner);
  void on_proof(const std::string& connection, const control::Proof& proof);
  // A Hello of another control protocol `version`: refused in that version's terms (version_refusal.hpp).
  void on_foreign_hello(const std::string& connection, std::uint32_t version);
  void welcome(const std::string& connection, const std::string& robot, const std::string& error);
  // Throws zmq::error_t (EHOSTUNREACH) when the connection is gone.
  void send(const std::string& connection, const control::Frame& frame);
  void send_bytes(const std::string& connection, const std::string& bytes);

  // A Hello answered with a Challenge, waiting for its Proof.
  struct Pending {
    std::string robot;
    std::string nonce;
    std::uint64_t order{0};  // for evicting the oldest when strangers fill the table
  };

  WorldServerOptions options_;
  zmq::context_t context_;
  std::unique_ptr<ZapAuthenticator> zap_;  // before router_: it must outlive the socket it authenticates for
  zmq::socket_t router_;
  std::string endpoint_;
  std::set<std::string> team_;
  std::map<std::string, std::string> conn_of_;   // robot → connection (routing id)
  std::map<std::string, std::string> robot_of_;  // connection → robot
  std::map<std::string, std::uint64_t> seq_;     // robot → last request seq
  std::map<std::string, Pending> pending_;       // connection → its open challenge
  std::uint64_t pending_order_{0};
  std::unique_ptr<LogLimiter> log_;
  std::string failure_;
  std::optional<std::chrono::steady_clock::time_point> wall_start_;
  bool running_{false};                           // wait_for_agents is over: no more joins
  ControlStats stats_;
};

// The world's ROUTER: the one place the world's control socket is made and bound (CURVE
// options and the frame limit go here: libzmq drops a connection whose frame header announces
// more than `max_frame` bytes before allocating any of it). Returns the bound socket;
// `endpoint` receives the resolved endpoint.
zmq::socket_t make_world_socket(zmq::context_t& context, const std::string& bind, std::string& endpoint,
                                const WorldCurve* curve = nullptr, const ZapAuthenticator* zap = nullptr,
                                std::size_t max_frame = kMaxControlFrameBytes);

}  // namespace demir::distributed
