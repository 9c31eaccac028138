// The world without CURVE against strangers, with the real executables over real tcp
// (docs/reliability.md, "Security model"): a forger who knows the robot ids and has recorded a
// whole join cannot claim a robot; a 2 GiB frame header does not make the world buffer it;
// a flood of garbage gives a bounded number of log lines; an endpoint other hosts can reach
// is bound only with --insecure.
#include "child.hpp"
#include "dist_fixture.hpp"
#include "raw_peer.hpp"

#include <demir/distributed/bind_exposure.hpp>
#include <demir/distributed/config_hash.hpp>
#include <demir/distributed/hello_proof.hpp>
#include <demir/distributed/world_server.hpp>

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <cstring>
#include <fstream>
#include <netinet/in.h>
#include <sys/socket.h>
#include <thread>

namespace {

using namespace demir::test;

std::vector<std::unique_ptr<Child>> real_agents(const World& w) {
  std::vector<std::unique_ptr<Child>> agents;
  for (const char* r : {"r1", "r2", "r3", "r4"}) agents.push_back(w.agent(r));
  return agents;
}

// The run ends achieved and every agent leaves after Shutdown.
void expect_achieved(World& w, std::vector<std::unique_ptr<Child>>& agents) {
  const auto code = w.child->wait(90);
  ASSERT_TRUE(code) << "the world did not finish";
  EXPECT_EQ(*code, 0) << slurp(w.out / "world.log");
  for (auto& a : agents) EXPECT_EQ(a->wait(20), 0);
  const auto events = events_of(w.out / "events.jsonl");
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back()["type"], "mission_end");
  EXPECT_EQ(events.back()["achieved"], true);
}

// "kB" of a line of /proc/PID/status ("VmHWM:", "VmRSS:"); -1 when absent.
long status_kb(pid_t pid, const std::string& key) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(key.size()));
  return -1;
}

int port_of(const std::string& endpoint) { return std::stoi(endpoint.substr(endpoint.rfind(':') + 1)); }

// A ZMTP 3.0 peer written by hand on a plain TCP socket (RFC 23/ZMTP): NULL mechanism, socket
// type DEALER. Lets the test send what no libzmq would: a frame header announcing 2 GiB.
class RawZmtp {
 public:
  explicit RawZmtp(int port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      ::close(fd_);
      fd_ = -1;
    }
    timeval tv{5, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~RawZmtp() {
    if (fd_ >= 0) ::close(fd_);
  }
  [[nodiscard]] bool connected() const { return fd_ >= 0; }

  // Greeting and READY both ways; true when the world's READY came back.
  bool handshake() {
    std::string greeting(64, '\0');
    greeting[0] = '\xff';
    greeting[9] = '\x7f';
    greeting[10] = 3;  // version 3.0
    greeting[11] = 0;
    std::memcpy(&greeting[12], "NULL", 4);
    if (!write_all(greeting)) return false;
    std::string theirs;
    if (!read_exact(64, theirs) || theirs[0] != '\xff' || theirs[10] != 3) return false;
    std::string ready = "\x05READY";
    ready += property("Socket-Type", "DEALER");
    ready += property("Identity", "stranger-zmtp");
    if (!write_all(header(0x04, ready.size()) + ready)) return false;
    const auto cmd = read_frame();
    return cmd && (cmd->first & 0x04) && cmd->second.rfind("\x05READY", 0) == 0;
  }

  static std::string header(unsigned char flags, std::uint64_t size) {
    std::string h;
    if (size < 256) {
      h += static_cast<char>(flags);
      h += static_cast<char>(size);
    } else {
      h += static_cast<char>(flags | 0x02);  // long frame: 8-byte size, network order
      for (int i = 7; i >= 0; --i) h += static_cast<char>((size >> (8 * i)) & 0xff);
    }
    return h;
  }
  bool send_message(const std::string& body) { return write_all(header(0x00, body.size()) + body); }
  bool write_all(const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::send(fd_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
      if (n <= 0) return false;
      done += static_cast<std::size_t>(n);
    }
    return true;
  }
  // One frame: (flags, body).
  std::optional<std::pair<unsigned char, std::string>> read_frame() {
    std::string h;
    if (!read_exact(1, h)) return std::nullopt;
    const auto flags = static_cast<unsigned char>(h[0]);
    std::uint64_t size = 0;
    std::string s;
    if (!read_exact(flags & 0x02 ? 8 : 1, s)) return std::nullopt;
    for (unsigned char c : s) size = (size << 8) | c;
    if (size > (1u << 20)) return std::nullopt;
    std::string body;
    if (!read_exact(size, body)) return std::nullopt;
    return std::make_pair(flags, body);
  }

 private:
  static std::string property(const std::string& name, const std::string& value) {
    std::string p(1, static_cast<char>(name.size()));
    p += name;
    for (int i = 3; i >= 0; --i) p += static_cast<char>((value.size() >> (8 * i)) & 0xff);
    return p + value;
  }
  bool read_exact(std::size_t n, std::string& out) {
    out.assign(n, '\0');
    std::size_t done = 0;
    while (done < n) {
      const ssize_t r = ::recv(fd_, out.data() + done, n - done, 0);
      if (r <= 0) return false;
      done += static_cast<std::size_t>(r);
    }
    return true;
  }
  int fd_{-1};
};

TEST(Strangers, AForgerWithARecordedJoinCannotClaimARobot) {
  const std::string key = warmup_hash();
  // A join recorded in full on an earlier world of the same config: Hello r1, its nonce, and
  // the proof the real agent sent (made here with the key, which a forger does not have).
  std::string recorded_nonce, recorded_mac;
  {
    World earlier("strangers_earlier", kWarmup, {"--wait-agents", "3"});
    ASSERT_FALSE(earlier.endpoint.empty());
    RawPeer agent(earlier.endpoint, "r1#recorded");
    const auto nonce = agent.challenge("r1");
    ASSERT_TRUE(nonce);
    recorded_nonce = *nonce;
    EXPECT_EQ(recorded_nonce.size(), demir::distributed::kNonceBytes);
    recorded_mac = demir::distributed::hello_proof(key, recorded_nonce, "r1");
    control::Frame proof;
    proof.mutable_proof()->set_mac(recorded_mac);
    agent.send(proof);
    const auto w = agent.next();
    ASSERT_TRUE(w && w->has_welcome());
    ASSERT_TRUE(w->welcome().accepted()) << "the recorded join must be a valid one: " << w->welcome().error();
  }

  World w("strangers_forger", kWarmup, {"--agent-timeout", "2"});
  ASSERT_FALSE(w.endpoint.empty());
  // Replay: same robot, the recorded proof, to a fresh challenge.
  RawPeer forger(w.endpoint, "r1#forger");
  const auto nonce = forger.challenge("r1");
  ASSERT_TRUE(nonce);
  EXPECT_NE(*nonce, recorded_nonce) << "a nonce must never repeat";
  control::Frame replay;
  replay.mutable_proof()->set_mac(recorded_mac);
  forger.send(replay);
  auto refused = forger.next();
  ASSERT_TRUE(refused && refused->has_welcome());
  EXPECT_FALSE(refused->welcome().accepted());
  // Says nothing a stranger could use: no hash, no digest, no team.
  EXPECT_EQ(refused->welcome().error(), "config mismatch (both sides need the same config and mission files)");
  const std::string hex = demir::distributed::config_hash(demir::load_run_config(kWarmup));
  EXPECT_EQ(refused->welcome().error().find(hex.substr(0, 16)), std::string::npos);

  // The same proof again on the same connection: its challenge is spent.
  forger.send(replay);
  refused = forger.next();
  ASSERT_TRUE(refused && refused->has_welcome());
  EXPECT_FALSE(refused->welcome().accepted());
  // Every refusal to a stranger is the same line, whatever robot it names.
  RawPeer prober(w.endpoint, "prober");
  EXPECT_EQ(prober.hello("r9", std::string(32, '\0')).error(),
            "config mismatch (both sides need the same config and mission files)");

  // The real agents join (r1 included) and the mission completes.
  auto agents = real_agents(w);
  expect_achieved(w, agents);
  const auto d = json_of(w.out / "distributed.json");
  EXPECT_EQ(d["refused_hellos"], 3) << d.dump();
  EXPECT_TRUE(d["dead_agents"].empty()) << d.dump();
  const auto log = slurp(w.out / "world.log");
  EXPECT_NE(log.find("robot r1 joined"), std::string::npos) << log;
  EXPECT_EQ(log.find(hex.substr(0, 16)), std::string::npos) << "the world's log shows the config hash";
}

TEST(Strangers, ATwoGibFrameHeaderDoesNotGrowTheWorld) {
  World w("strangers_big_frame", kWarmup, {"--wait-agents", "30"});
  ASSERT_FALSE(w.endpoint.empty());
  RawZmtp raw(port_of(w.endpoint));
  ASSERT_TRUE(raw.connected());
  ASSERT_TRUE(raw.handshake()) << "the hand-made ZMTP handshake failed: the test would prove nothing";
  // The session is real: a Hello on it gets the world's Challenge.
  control::Frame hello;
  hello.mutable_hello()->set_robot("r1");
  ASSERT_TRUE(raw.send_message(demir::distributed::encode(hello)));
  const auto answer = raw.read_frame();
  ASSERT_TRUE(answer) << "no answer to a Hello over the hand-made session";
  const auto challenge = demir::distributed::decode(answer->second);
  ASSERT_TRUE(challenge && challenge.frame->has_challenge()) << challenge.error;

  // 2 GiB announced, then up to 384 MiB streamed for as long as the world reads it.
  const long before = status_kb(w.child->pid(), "VmRSS:");
  ASSERT_TRUE(raw.write_all(RawZmtp::header(0x00, 2ull << 30)));
  const std::string chunk(1 << 20, 'x');
  std::size_t streamed = 0;
  while (streamed < (384u << 20) && raw.write_all(chunk)) streamed += chunk.size();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const long peak = status_kb(w.child->pid(), "VmHWM:");
  ASSERT_GT(peak, 0);
  RecordProperty("world_peak_kb", static_cast<int>(peak));
  std::printf("world peak resident memory %ld kB (%ld kB before), %zu MiB streamed\n", peak, before, streamed >> 20);
#ifdef __SANITIZE_ADDRESS__
  // AddressSanitizer's shadow memory and quarantine alone are past 64 MB: what the frame adds.
  EXPECT_LT(peak - before, 32 * 1024)
#else
  EXPECT_LT(peak, 64 * 1024)
#endif
      << "the world's peak resident memory is " << peak / 1024 << " MB (" << before / 1024 << " MB before) after "
      << (streamed >> 20) << " MiB of a 2 GiB frame";

  // The world goes on: the real agents join and the mission completes.
  auto agents = real_agents(w);
  expect_achieved(w, agents);
}

TEST(Strangers, TwentyThousandGarbageFramesLogABoundedNumberOfLines) {
  World w("strangers_garbage", kWarmup, {"--wait-agents", "60"});
  ASSERT_FALSE(w.endpoint.empty());
  RawPeer junk(w.endpoint, "junk");
  junk.s.set(zmq::sockopt::linger, 10000);  // every frame reaches the world before the peer goes
  for (int i = 0; i < 20000; ++i) junk.send_raw("\xff\xfe not protobuf " + std::to_string(i));
  auto agents = real_agents(w);
  expect_achieved(w, agents);
  const auto d = json_of(w.out / "distributed.json");
  EXPECT_EQ(d["malformed_frames"], 20000) << d.dump();
  const std::uint64_t suppressed = d["log_lines_suppressed"];
  EXPECT_GT(suppressed, 19000u) << d.dump();
  const auto log = slurp(w.out / "world.log");
  const auto lines = std::count(log.begin(), log.end(), '\n');
  EXPECT_LT(lines, 80) << "the world wrote " << lines << " lines for 20 000 garbage frames";
  EXPECT_NE(log.find("more lines about peers"), std::string::npos) << "no summary line:\n" << log;
}

TEST(Strangers, AnEndpointOtherHostsReachNeedsInsecureWithoutCurve) {
  const auto out = fresh("strangers_insecure");
  for (const std::string cmd : {"world", "launch"}) {
    const auto log = out / (cmd + ".log");
    const int code = demir_cli(cmd + " " + kWarmup + " --bind 'tcp://*:0' --out " + (out / cmd).string() +
                               " --wait-agents 1 --quiet 2>" + log.string());
    EXPECT_EQ(code, 2) << cmd;
    const auto text = slurp(log);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
    EXPECT_NE(text.find("--insecure"), std::string::npos) << text;
    EXPECT_NE(text.find("without CURVE"), std::string::npos) << text;
  }
  // With --insecure it binds (and, with no agents, gives up after the wait: exit 2 naming them).
  const auto log = (out / "insecure_ok.log").string();
  Child world({"world", kWarmup, "--bind", "tcp://*:0", "--insecure", "--out", (out / "ok").string(), "--wait-agents",
               "1", "--quiet"},
              log);
  const std::string line = world.read_line();
  EXPECT_EQ(line.rfind("endpoint tcp://0.0.0.0:", 0), 0u) << line << slurp(log);
  EXPECT_EQ(world.wait(20), 2);
  EXPECT_NE(slurp(log).find("no agent joined"), std::string::npos) << slurp(log);
}

TEST(Strangers, TheWorldSendsNoFrameAboveTheLimitAndSaysWhy) {
  // A world of one robot with a 1 KiB frame limit; a hand-driven agent joins it.
  demir::distributed::WorldServerOptions so;
  so.robots = {"r1"};
  so.config_key = std::string(32, 'k');
  so.max_frame = 1024;
  demir::distributed::WorldServer server(so);
  RawPeer agent(server.endpoint(), "r1#raw");
  std::thread join([&] { EXPECT_TRUE(agent.hello("r1", so.config_key).accepted()); });
  server.wait_for_agents(10);
  join.join();
  // A Step whose state is 2 KiB: refused before sending, with the reason.
  control::Request step;
  step.mutable_step()->set_now(1.0);
  for (int i = 0; i < 256; ++i) step.mutable_step()->mutable_state()->add_proximity(0.5);
  EXPECT_FALSE(server.request("r1", step));
  EXPECT_NE(server.failure().find("above the control frame limit of 1024"), std::string::npos) << server.failure();
  EXPECT_FALSE(agent.next(300)) << "the oversized request reached the agent";
}

TEST(Strangers, OnlyLoopbackAndLocalEndpointsCountAsPrivate) {
  using demir::distributed::remote_exposure;
  for (const char* local : {"tcp://127.0.0.1:5555", "tcp://127.3.2.1:0", "tcp://localhost:7", "tcp://[::1]:5555",
                            "tcp://lo:5555", "ipc:///tmp/demir.sock", "inproc://world"})
    EXPECT_EQ(remote_exposure(local), "") << local;
  for (const char* remote : {"tcp://*:5555", "tcp://0.0.0.0:5555", "tcp://10.0.0.1:5555", "tcp://[::]:5555",
                             "tcp://eth0:5555", "tcp://world-host:5555", "tcp://128.0.0.1:1", "ws://127.0.0.1:1"})
    EXPECT_NE(remote_exposure(remote), "") << remote;
  EXPECT_EQ(demir::distributed::insecure_bind_refusal("demir world", "tcp://*:1", true, false), "") << "CURVE is enough";
  EXPECT_EQ(demir::distributed::insecure_bind_refusal("demir world", "tcp://*:1", false, true), "") << "so is --insecure";
}

}  // namespace
