// What only the ZeroMQ radio does: real tcp between two transports (as two processes would),
// raw bytes from a foreign socket, bandwidth and range over the wire, determinism.
#include <demir/comms/frame.hpp>
#include <demir/config/params.hpp>
#include <demir/interfaces/transport.hpp>
#include <demir/plugin/loader.hpp>

#include <gtest/gtest.h>
#include <zmq.hpp>

#include <chrono>
#include <map>
#include <random>
#include <thread>

namespace {

class Env final : public demir::TransportEnvironment {
 public:
  [[nodiscard]] std::optional<demir::Vec2> position(const std::string& r) const override {
    const auto it = pos.find(r);
    if (it == pos.end()) return demir::Vec2(0, 0);  // not placed: at the origin
    return it->second;
  }
  [[nodiscard]] double now() const override { return t; }
  std::map<std::string, demir::Vec2> pos;
  double t{0.0};
};

std::shared_ptr<demir::Transport> make(demir::PluginLoader& loader, const std::string& yaml) {
  return loader.create<demir::Transport>("zmq_radio", demir::Params(YAML::Load(yaml), "<test>"));
}

// Polls `what` until it holds or 5 s pass: delivery across sockets without a shared settle.
template <class F>
bool eventually(F what) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < end) {
    if (what()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return what();
}

std::string hub_endpoint_of(int port) { return "tcp://127.0.0.1:" + std::to_string(port); }

// A DEALER connected to the hub on `port` that is no robot of ours: what a foreign process sends.
zmq::socket_t rogue_dealer(zmq::context_t& ctx, int port) {
  zmq::socket_t rogue(ctx, zmq::socket_type::dealer);
  rogue.set(zmq::sockopt::routing_id, "rogue");
  rogue.set(zmq::sockopt::linger, 0);
  rogue.connect(hub_endpoint_of(port));
  return rogue;
}

int free_port() {
  zmq::context_t ctx;
  zmq::socket_t s(ctx, zmq::socket_type::rep);
  s.bind("tcp://127.0.0.1:*");
  const std::string ep = s.get(zmq::sockopt::last_endpoint);
  return std::stoi(ep.substr(ep.rfind(':') + 1));
}

TEST(ZmqRadio, RefusesBadParams) {
  demir::PluginLoader loader;
  EXPECT_THROW(make(loader, "{mode: sideways}"), demir::InputError);
  EXPECT_THROW(make(loader, "{mode: connect}"), demir::InputError);  // where to?
  EXPECT_THROW(make(loader, "{endpoint: 'udp://x'}"), demir::InputError);
  EXPECT_THROW(make(loader, "{endpoint: 'inproc://x', mode: connect}"), demir::InputError);
  EXPECT_THROW(make(loader, "{ranje: 3}"), demir::InputError);
  // An endpoint this machine cannot bind is refused with the parameters, where validate sees it.
  EXPECT_THROW(make(loader, "{endpoint: 'tcp://256.1.1.1:1'}"), demir::InputError);
  EXPECT_THROW(make(loader, "{endpoint: 'tcp://10.255.255.1:5555'}"), demir::InputError);
  Env env;
  auto u = make(loader, "{}");
  u->open({"a", "b"}, {"a"}, env, 1);
  EXPECT_THROW(u->send({"b", "a", "b is not attached here"}), demir::InputError);
}

TEST(ZmqRadio, TwoProcessesOverTcp) {
  demir::PluginLoader loader;
  const int port = free_port();
  Env env;
  auto hub = make(loader, "{endpoint: '" + hub_endpoint_of(port) + "', mode: bind}");
  auto far = make(loader, "{endpoint: '" + hub_endpoint_of(port) + "', mode: connect}");
  hub->open({"a", "b"}, {"a"}, env, 1);
  far->open({"a", "b"}, {"b"}, env, 1);
  // b's connection may take a moment: until then the hub drops what it cannot route.
  std::vector<demir::Envelope> got;
  ASSERT_TRUE(eventually([&] {
    hub->send({"a", "b", "over tcp"});
    (void)hub->stats();
    auto g = far->receive("b");
    got.insert(got.end(), g.begin(), g.end());
    return !got.empty();
  }));
  EXPECT_EQ(got[0].from, "a");
  EXPECT_EQ(got[0].payload, "over tcp");
  far->send({"b", "", "back"});
  std::vector<demir::Envelope> back;
  ASSERT_TRUE(eventually([&] {
    auto g = hub->receive("a");
    back.insert(back.end(), g.begin(), g.end());
    return !back.empty();
  }));
  EXPECT_EQ(back[0].from, "b");
  EXPECT_EQ(back[0].to, "");
  far->close();
  hub->close();
}

TEST(ZmqRadio, ForeignSocketBytesAreCountedNotFatal) {
  demir::PluginLoader loader;
  const int port = free_port();
  Env env;
  auto t = make(loader, "{endpoint: '" + hub_endpoint_of(port) + "', max_payload: 64}");
  t->open({"a", "b"}, {"a", "b"}, env, 1);
  zmq::context_t ctx;
  auto rogue = rogue_dealer(ctx, port);
  rogue.send(zmq::str_buffer("junk"), zmq::send_flags::none);
  rogue.send(zmq::str_buffer("two"), zmq::send_flags::sndmore);
  rogue.send(zmq::str_buffer("parts"), zmq::send_flags::none);
  std::string huge = "DR\x01\x01\x01\x01";
  huge += std::string(18, '\0');
  huge += std::string("\x00\x01\x00\x00", 4);  // announces 256 bytes > max_payload 64
  huge += "ab" + std::string(256, 'x');
  rogue.send(zmq::buffer(huge), zmq::send_flags::none);
  EXPECT_TRUE(eventually([&] { return t->stats().malformed == 3; })) << t->stats().malformed;
  t->send({"a", "b", "still fine"});
  EXPECT_EQ(t->receive("b").size(), 1u);
}

// A peer announcing a message longer than any the radio sends (a batch plus its last delivery at
// max_payload) is dropped by libzmq before the hub buffers it: nothing of it reaches the
// decoder, and the radio goes on. Without ZMQ_MAXMSGSIZE the hub would read it whole.
TEST(ZmqRadio, AMessageOverTheSizeLimitIsNeverBuffered) {
  demir::PluginLoader loader;
  const int port = free_port();
  Env env;
  auto t = make(loader, "{endpoint: '" + hub_endpoint_of(port) + "', max_payload: 64}");
  t->open({"a", "b"}, {"a", "b"}, env, 1);
  zmq::context_t ctx;
  auto rogue = rogue_dealer(ctx, port);
  const std::string oversized(1 << 20, 'x');  // 1 MiB: the limit here is 64 KiB + two frames of 64 bytes and headers
  rogue.send(zmq::buffer(oversized), zmq::send_flags::none);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  while (std::chrono::steady_clock::now() < until && t->stats().malformed == 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(t->stats().malformed, 0u) << "the hub read the oversized message";
  t->send({"a", "b", "still fine"});
  EXPECT_EQ(t->receive("b").size(), 1u);
}

TEST(ZmqRadio, GoodFramesBeforeDamageInOneMessageStillArrive) {
  // Frames travel back to back in one ZeroMQ message; damage loses only what cannot be delimited.
  demir::PluginLoader loader;
  Env env;
  auto t = make(loader, "{}");
  t->open({"a", "b"}, {"a", "b"}, env, 1);
  std::string message;
  demir::comms::encode(demir::comms::FrameKind::data, 0, 0.0, "a", "b", "first", message);
  demir::comms::encode(demir::comms::FrameKind::data, 1, 0.0, "a", "b", "second", message);
  message += "DR\x01";  // a third frame cut short
  ASSERT_TRUE(t->inject_raw("a", message));
  const auto got = t->receive("b");
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].payload, "first");
  EXPECT_EQ(got[1].payload, "second");
  EXPECT_EQ(t->stats().malformed, 1u);
  // A frame naming another sender than its connection is refused on its own.
  std::string spoof;
  demir::comms::encode(demir::comms::FrameKind::data, 2, 0.0, "b", "a", "not from b", spoof);
  ASSERT_TRUE(t->inject_raw("a", spoof));
  EXPECT_TRUE(t->receive("a").empty());
  EXPECT_EQ(t->stats().malformed, 2u);
  // Nor may a frame claim a send time ahead of the radio's clock: it would stall its sender.
  std::string future;
  demir::comms::encode(demir::comms::FrameKind::data, 3, 1e9, "a", "b", "from the future", future);
  ASSERT_TRUE(t->inject_raw("a", future));
  EXPECT_TRUE(t->receive("b").empty());
  EXPECT_EQ(t->stats().malformed, 3u);
  t->send({"a", "b", "now"});
  EXPECT_EQ(t->receive("b").size(), 1u);
}

TEST(ZmqRadio, MutatedMessagesNeverCrashTheHub) {
  demir::PluginLoader loader;
  Env env;
  auto t = make(loader, "{max_payload: 4096}");
  t->open({"a", "b", "c"}, {"a", "b", "c"}, env, 1);
  std::mt19937_64 rng(8);
  std::string good;
  demir::comms::encode(demir::comms::FrameKind::data, 0, 0.0, "a", "b", "payload one", good);
  demir::comms::encode(demir::comms::FrameKind::data, 1, 0.0, "a", "", "payload two", good);
  std::uint64_t injected = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string m = good;
    for (int f = 0, n = 1 + static_cast<int>(rng() % 3); f < n; ++f) m[rng() % m.size()] = static_cast<char>(rng());
    if (rng() % 3 == 0) m.resize(rng() % (m.size() + 16), '\x7f');
    ASSERT_TRUE(t->inject_raw("a", m));
    ++injected;
    if (i % 500 == 0) (void)t->stats();
  }
  const auto s = t->stats();
  EXPECT_GT(s.malformed, 0u);
  EXPECT_LE(s.malformed, injected);
  for (const char* r : {"a", "b", "c"}) (void)t->receive(r);  // whatever got through is ordinary mail
  t->send({"a", "b", "alive"});
  const auto got = t->receive("b");
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(got.back().payload, "alive");
}

TEST(ZmqRadio, BandwidthDelaysOverTheWire) {
  demir::PluginLoader loader;
  Env env;
  auto t = make(loader, "{bandwidth: 1000}");
  t->open({"a", "b"}, {"a", "b"}, env, 1);
  t->send({"a", "b", std::string(500, 'x')});
  t->send({"a", "b", std::string(500, 'y')});
  EXPECT_EQ(t->next_delivery(), std::optional<double>(0.5));
  env.t = 0.5;
  EXPECT_EQ(t->receive("b").size(), 1u);
  EXPECT_EQ(t->next_delivery(), std::optional<double>(1.0));
  env.t = 1.0;
  EXPECT_EQ(t->receive("b").size(), 1u);
}

TEST(ZmqRadio, LossRisesTowardsTheEdgeOfRange) {
  demir::PluginLoader loader;
  Env env;
  env.pos = {{"a", {0, 0}}, {"near", {10, 0}}, {"edge", {95, 0}}};
  auto t = make(loader, "{range: 100, loss: 0.0, loss_at_range: 1.0}");
  t->open({"a", "near", "edge"}, {"a", "near", "edge"}, env, 3);
  for (int i = 0; i < 2000; ++i) t->send({"a", "", "x"});
  EXPECT_NEAR(t->receive("near").size() / 2000.0, 0.90, 0.03);
  EXPECT_NEAR(t->receive("edge").size() / 2000.0, 0.05, 0.02);
}

TEST(ZmqRadio, DeterministicOverTcpWithJitterLossDuplication) {
  demir::PluginLoader loader;
  auto run = [&] {
    Env env;
    auto t = make(loader, "{endpoint: 'tcp://127.0.0.1:*', loss: 0.2, jitter: 0.05, duplicate: 0.1}");
    t->open({"a", "b", "c"}, {"a", "b", "c"}, env, 99);
    std::vector<std::string> log;
    for (int i = 0; i < 3000; ++i) {
      t->send({i % 3 == 0 ? "a" : i % 3 == 1 ? "b" : "c", i % 5 ? "" : "a", std::to_string(i)});
      if (i % 100 == 0) env.t += 0.01;
    }
    while (auto nd = t->next_delivery()) {
      env.t = *nd;
      for (const char* r : {"a", "b", "c"})
        for (const auto& m : t->receive(r)) log.push_back(std::to_string(env.t) + r + m.from + m.payload.str());
    }
    const auto s = t->stats();
    EXPECT_EQ(s.malformed, 0u);
    EXPECT_GT(s.delivered, s.sent);  // broadcasts and duplicates
    return log;
  };
  const auto first = run();
  EXPECT_GT(first.size(), 3000u);
  EXPECT_EQ(first, run());
}

}  // namespace
