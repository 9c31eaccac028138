// Contract every transport must meet (docs/transport.md): the runner relies on it to run
// message rounds in simulated time. A feature is requested through the plugin's parameters;
// a plugin that refuses the parameter (it lacks the feature) has that test skipped, with the
// plugin's own refusal as the reason.
#include <demir/config/params.hpp>
#include <demir/interfaces/transport.hpp>
#include <demir/sdk/contract/params_contract.hpp>
#include <demir/sdk/contract/plugin_under_test.hpp>

#include <map>
#include <set>

namespace {

using demir::Envelope;
using demir::Transport;
using demir::contract::PluginUnderTest;

class Env final : public demir::TransportEnvironment {
 public:
  [[nodiscard]] std::optional<demir::Vec2> position(const std::string& robot) const override {
    const auto it = pos.find(robot);
    if (it == pos.end()) return std::nullopt;
    return it->second;
  }
  [[nodiscard]] double now() const override { return t; }
  std::map<std::string, demir::Vec2> pos;
  double t{0.0};
};

class TransportContract : public ::testing::Test {
 protected:
  void SetUp() override {
    loader_ = PluginUnderTest::get().loader();
    env_.pos = {{"a", {0, 0}}, {"b", {5, 0}}, {"c", {20, 0}}};
  }
  void TearDown() override {
    if (transport_) transport_->close();
  }

  // Creates and opens the plugin with `yaml` as its params; false (and the test skipped by the
  // caller) when the plugin refuses one of `feature_keys`.
  bool make(const std::string& yaml, const std::vector<std::string>& feature_keys = {}, std::uint64_t seed = 7) {
    try {
      transport_ = loader_->create<Transport>(PluginUnderTest::get().id, demir::Params(YAML::Load(yaml), "<contract>"));
    } catch (const demir::InputError& e) {
      const std::string what = e.what();
      for (const auto& k : feature_keys)
        if (what.find(k) != std::string::npos) {
          skip_reason_ = "plugin lacks '" + k + "': " + what;
          return false;
        }
      ADD_FAILURE() << "plugin refused valid params:\n" << yaml << "\n" << what;
      return false;
    }
    transport_->open({"a", "b", "c"}, {"a", "b", "c"}, env_, seed);
    return true;
  }

  std::vector<Envelope> recv(const std::string& robot) { return transport_->receive(robot); }

  Env env_;
  std::unique_ptr<demir::PluginLoader> loader_;
  std::shared_ptr<Transport> transport_;
  std::string skip_reason_;
};

#define MAKE_OR_SKIP(...)                                              \
  do {                                                                 \
    if (!make(__VA_ARGS__)) {                                          \
      if (HasFailure()) return;                                        \
      GTEST_SKIP() << skip_reason_;                                    \
    }                                                                  \
  } while (0)

TEST_F(TransportContract, ExampleYamlIsAccepted) {
  // The manifest's example (what `demir plugins describe` prints and the README shows) must be a
  // valid configuration of the plugin itself.
  const auto& rec = loader_->find(demir::plugin::Kind::transport, PluginUnderTest::get().id);
  const YAML::Node example = YAML::Load(rec.example_yaml);
  ASSERT_TRUE(example["transport"]) << rec.example_yaml;
  EXPECT_EQ(example["transport"]["id"].as<std::string>(), PluginUnderTest::get().id);
  const demir::Params params(example["transport"]["params"], "<example_yaml>");
  std::shared_ptr<Transport> t;
  ASSERT_NO_THROW(t = loader_->create<Transport>(PluginUnderTest::get().id, params));
  t->open({"a", "b"}, {"a", "b"}, env_, 1);
  t->send({"a", "b", "defaults work"});
  EXPECT_EQ(t->receive("b").size(), 1u);
  t->close();
}

TEST_F(TransportContract, UnicastReachesOnlyItsReceiver) {
  MAKE_OR_SKIP("{}");
  transport_->send({"a", "b", "hello"});
  const auto b = recv("b");
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].from, "a");
  EXPECT_EQ(b[0].to, "b");
  EXPECT_EQ(b[0].payload, "hello");
  EXPECT_TRUE(recv("c").empty());
  EXPECT_TRUE(recv("a").empty());
  EXPECT_EQ(transport_->stats().sent, 1u);
  EXPECT_EQ(transport_->stats().bytes_sent, 5u);
  EXPECT_EQ(transport_->stats().delivered, 1u);
  EXPECT_FALSE(transport_->next_delivery().has_value());
}

// receive_shared() is the runner's path: it must deliver exactly what receive() would, in the
// same order, and count the same (a transport that overrides it to share envelopes included).
TEST_F(TransportContract, SharedReceiveDeliversWhatReceiveWould) {
  MAKE_OR_SKIP("{}");
  for (int i = 0; i < 5; ++i) {
    transport_->send({"a", "", "all " + std::to_string(i)});
    transport_->send({"c", "b", "to b " + std::to_string(i)});
  }
  const auto copied = recv("c");  // what c sees: a's five broadcasts
  const auto shared = transport_->receive_shared("b");
  ASSERT_EQ(copied.size(), 5u);
  ASSERT_EQ(shared.size(), 10u);
  std::vector<std::string> from_a;
  for (const auto& e : shared) {
    ASSERT_TRUE(e);
    if (e->from == "a") from_a.push_back(e->payload.str());
  }
  ASSERT_EQ(from_a.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(from_a[i], copied[i].payload.str()) << "in per-sender order";
  EXPECT_TRUE(transport_->receive_shared("b").empty()) << "taken once";
  EXPECT_EQ(transport_->stats().delivered, 15u);
}

// receive_view() is the runner's path too: the same deliveries as pointers, which stay valid
// until the next receive call, whatever is sent meanwhile (the runner sends its agents' replies
// between two receives).
TEST_F(TransportContract, ViewReceiveDeliversWhatReceiveWould) {
  MAKE_OR_SKIP("{}");
  for (int i = 0; i < 5; ++i) {
    transport_->send({"a", "", "all " + std::to_string(i)});
    transport_->send({"c", "b", "to b " + std::to_string(i)});
  }
  const auto copied = recv("c");
  std::vector<const demir::Envelope*> view;
  std::vector<std::shared_ptr<const demir::Envelope>> hold;
  transport_->receive_view("b", view, hold);
  ASSERT_EQ(copied.size(), 5u);
  ASSERT_EQ(view.size(), 10u);
  for (int i = 0; i < 200; ++i) transport_->send({"b", "", "later " + std::to_string(i)});  // may grow its queues
  std::vector<std::string> from_a, from_c;
  for (const auto* e : view) {
    ASSERT_NE(e, nullptr);
    (e->from == "a" ? from_a : from_c).push_back(e->payload.str());
    EXPECT_EQ(e->to, e->from == "a" ? "" : "b");
  }
  ASSERT_EQ(from_a.size(), 5u);
  ASSERT_EQ(from_c.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(from_a[i], copied[i].payload.str()) << "in per-sender order";
    EXPECT_EQ(from_c[i], "to b " + std::to_string(i)) << "in per-sender order";
  }
  transport_->receive_view("b", view, hold);
  EXPECT_TRUE(view.empty()) << "taken once";
  EXPECT_EQ(transport_->stats().delivered, 15u);
}

// Many rounds, every robot viewing each: the views stay right while the transport drops what
// everyone has read.
TEST_F(TransportContract, ViewsStayRightOverManyRounds) {
  MAKE_OR_SKIP("{}");
  std::vector<const demir::Envelope*> view;
  std::vector<std::shared_ptr<const demir::Envelope>> hold;
  std::uint64_t expected = 0;
  for (int round = 0; round < 300; ++round) {
    for (const char* s : {"a", "b", "c"}) transport_->send({s, "", std::string(s) + std::to_string(round)});
    for (const char* r : {"a", "b", "c"}) {
      transport_->receive_view(r, view, hold);
      std::vector<std::string> got;
      for (const auto* e : view) got.push_back(e->payload.str());
      std::vector<std::string> want;
      for (const char* s : {"a", "b", "c"})
        if (std::string(s) != r) want.push_back(std::string(s) + std::to_string(round));
      ASSERT_EQ(got, want) << "round " << round << ", robot " << r;
      expected += want.size();
    }
  }
  EXPECT_EQ(transport_->stats().delivered, expected);
}

TEST_F(TransportContract, BroadcastReachesEveryoneButTheSender) {
  MAKE_OR_SKIP("{}");
  transport_->send({"a", "", std::string("\0\x01\xff", 3)});  // payloads are bytes, not text
  for (const char* r : {"b", "c"}) {
    const auto got = recv(r);
    ASSERT_EQ(got.size(), 1u) << r;
    EXPECT_EQ(got[0].from, "a");
    EXPECT_EQ(got[0].to, "") << "a broadcast stays marked as one";
    EXPECT_EQ(got[0].payload, std::string("\0\x01\xff", 3));
  }
  EXPECT_TRUE(recv("a").empty());
  EXPECT_EQ(transport_->stats().delivered, 2u);
}

TEST_F(TransportContract, ZeroLatencyIsReceivableAtTheSameTime) {
  MAKE_OR_SKIP("{}");
  env_.t = 3.25;
  transport_->send({"b", "a", "x"});
  EXPECT_EQ(transport_->next_delivery(), std::optional<double>(3.25));
  EXPECT_EQ(recv("a").size(), 1u);
}

TEST_F(TransportContract, PerSenderOrderIsKept) {
  // With jitter when the plugin has it, since jitter is what could reorder.
  if (!make("{latency: 0.01, jitter: 0.05}", {"jitter"})) {
    if (HasFailure()) return;
    MAKE_OR_SKIP("{latency: 0.01}", {"latency"});
  }
  for (int i = 0; i < 500; ++i) {
    transport_->send({"a", "c", std::to_string(i)});
    transport_->send({"b", "c", std::to_string(i)});
    env_.t += 0.001;
  }
  std::map<std::string, int> next{{"a", 0}, {"b", 0}};
  int got = 0;
  for (int step = 0; step < 2000 && got < 1000; ++step) {
    for (const auto& m : recv("c")) {
      EXPECT_EQ(m.payload, std::to_string(next[m.from])) << "from " << m.from;
      next[m.from] = std::stoi(m.payload) + 1;
      ++got;
    }
    const auto nd = transport_->next_delivery();
    if (!nd) break;
    env_.t = std::max(env_.t, *nd);
  }
  EXPECT_EQ(got, 1000);
}

TEST_F(TransportContract, LossRateMatchesWithinTwoPoints) {
  MAKE_OR_SKIP("{loss: 0.3}", {"loss"});
  constexpr int n = 10000;
  for (int i = 0; i < n; ++i) transport_->send({"a", "b", "m"});
  const auto got = recv("b");
  const double rate = 1.0 - static_cast<double>(got.size()) / n;
  EXPECT_NEAR(rate, 0.3, 0.02);
  EXPECT_EQ(transport_->stats().dropped + transport_->stats().delivered, static_cast<std::uint64_t>(n));
}

TEST_F(TransportContract, SameSeedSameDeliveries) {
  auto run = [&](std::uint64_t seed) {
    std::vector<std::string> log;
    env_.t = 0;
    if (!make("{loss: 0.5}", {"loss"}, seed)) return log;
    for (int i = 0; i < 300; ++i) transport_->send({i % 2 ? "a" : "b", "", std::to_string(i)});
    for (const char* r : {"a", "b", "c"})
      for (const auto& m : recv(r)) log.push_back(std::string(r) + "<" + m.from + ":" + m.payload.str());
    transport_->close();
    transport_.reset();
    return log;
  };
  const auto first = run(11);
  if (first.empty()) {
    if (HasFailure()) return;
    GTEST_SKIP() << skip_reason_;
  }
  EXPECT_EQ(first, run(11));
  EXPECT_NE(first, run(12)) << "the seed does not change the losses";
}

TEST_F(TransportContract, RangeCutsOff) {
  MAKE_OR_SKIP("{range: 10.0}", {"range"});
  transport_->send({"a", "", "ping"});  // b at 5 m, c at 20 m
  EXPECT_EQ(recv("b").size(), 1u);
  EXPECT_TRUE(recv("c").empty());
  transport_->send({"a", "c", "direct"});
  EXPECT_TRUE(recv("c").empty());
  EXPECT_EQ(transport_->stats().dropped, 2u);
  env_.pos["c"] = {9.5, 0};  // robots move; range is judged at send time
  transport_->send({"a", "c", "closer"});
  EXPECT_EQ(recv("c").size(), 1u);
}

TEST_F(TransportContract, RobotWithoutPositionIsOffTheAir) {
  MAKE_OR_SKIP("{}");
  env_.pos.erase("c");  // e.g. failed: the world no longer places it
  transport_->send({"a", "", "anyone?"});
  transport_->send({"c", "a", "from the grave"});
  EXPECT_EQ(recv("b").size(), 1u);
  EXPECT_TRUE(recv("c").empty());
  EXPECT_TRUE(recv("a").empty());
  EXPECT_EQ(transport_->stats().dropped, 2u);
}

TEST_F(TransportContract, DuplicationDeliversTwice) {
  MAKE_OR_SKIP("{duplicate: 1.0}", {"duplicate"});
  transport_->send({"a", "b", "echo"});
  const auto got = recv("b");
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].payload, "echo");
  EXPECT_EQ(got[1].payload, "echo");
  EXPECT_EQ(transport_->stats().delivered, 2u);
}

TEST_F(TransportContract, LatencyIsApplied) {
  MAKE_OR_SKIP("{latency: 0.5}", {"latency"});
  env_.t = 1.0;
  transport_->send({"a", "b", "late"});
  EXPECT_TRUE(recv("b").empty());
  ASSERT_TRUE(transport_->next_delivery().has_value());
  EXPECT_DOUBLE_EQ(*transport_->next_delivery(), 1.5);
  env_.t = 1.4999;
  EXPECT_TRUE(recv("b").empty());
  env_.t = 1.5;
  EXPECT_EQ(recv("b").size(), 1u);
  EXPECT_FALSE(transport_->next_delivery().has_value());
}

TEST_F(TransportContract, MalformedInputIsCountedAndDropped) {
  MAKE_OR_SKIP("{}");
  // Header: "DR", version, kind, sender length, receiver length, 2 reserved, seq, time, payload length.
  auto frame = [](std::uint8_t version, std::uint32_t payload_len, std::size_t actual_payload) {
    std::string f = "DR";
    f += static_cast<char>(version);
    f += '\x01';
    f += '\x01';
    f += '\x01';
    f += std::string(2, '\0');
    f += std::string(16, '\0');
    for (int i = 0; i < 4; ++i) f += static_cast<char>((payload_len >> (8 * i)) & 0xFF);
    f += "ab";
    f += std::string(actual_payload, 'x');
    return f;
  };
  const std::vector<std::string> bad = {
      "",                                  // empty
      "garbage that is not a frame at all",  // bad magic
      frame(1, 10, 3),                     // truncated payload
      frame(1, 0xFFFFFFF0u, 0),            // oversized announcement
      frame(99, 1, 1),                     // unknown version
      std::string(3, '\xff'),              // shorter than a header
  };
  if (!transport_->inject_raw("a", bad[0])) GTEST_SKIP() << "transport has no wire to inject into";
  for (std::size_t i = 1; i < bad.size(); ++i) ASSERT_TRUE(transport_->inject_raw("a", bad[i]));
  EXPECT_EQ(transport_->stats().malformed, bad.size());
  EXPECT_TRUE(recv("b").empty());
  // Still works afterwards.
  transport_->send({"a", "b", "ok"});
  const auto b = recv("b");
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].payload, "ok");
  EXPECT_EQ(transport_->stats().malformed, bad.size());
}

TEST_F(TransportContract, CleanShutdownWithMessagesInFlight) {
  MAKE_OR_SKIP("{latency: 10.0}", {"latency"});
  for (int i = 0; i < 100; ++i) transport_->send({"a", "", "in flight"});
  EXPECT_TRUE(recv("b").empty());
  transport_->close();
  EXPECT_EQ(transport_->stats().dropped, 200u) << "in-flight copies are counted as dropped";
  EXPECT_EQ(transport_->stats().delivered, 0u);
  transport_->send({"a", "b", "after close"});  // must not crash or deliver
  env_.t = 100;
  EXPECT_TRUE(recv("b").empty());
  transport_->close();  // twice is harmless
  transport_.reset();
}

DEMIR_PARAMS_CONTRACT_TESTS(TransportParams, demir::plugin::Kind::transport)

}  // namespace

DEMIR_CONTRACT_MAIN("demir_transport_contract")
