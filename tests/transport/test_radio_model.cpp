// The radio emulation model and the frame codec, driven directly (no plugin, no sockets).
#include <demir/comms/frame.hpp>
#include <demir/comms/mailbox.hpp>
#include <demir/comms/radio_model.hpp>
#include <demir/config/params.hpp>

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

namespace {

using demir::comms::RadioModel;
using demir::comms::RadioParams;

class Env final : public demir::TransportEnvironment {
 public:
  // Robots not placed stand at the origin; those in `off` are off the air.
  [[nodiscard]] std::optional<demir::Vec2> position(const std::string& r) const override {
    if (off.count(r)) return std::nullopt;
    const auto it = pos.find(r);
    if (it == pos.end()) return demir::Vec2(0, 0);
    return it->second;
  }
  [[nodiscard]] double now() const override { return 0.0; }
  std::map<std::string, demir::Vec2> pos;
  std::set<std::string> off;
};

RadioParams parse(const std::string& yaml) { return RadioParams::read(demir::Params(YAML::Load(yaml), "<test>")); }

TEST(RadioParams, RefusesBadValuesWithTheKey) {
  EXPECT_THROW(parse("{loss: 1.5}"), demir::InputError);
  EXPECT_THROW(parse("{latency: -1}"), demir::InputError);
  EXPECT_THROW(parse("{loss_at_range: 0.5}"), demir::InputError);  // no range to scale with
  EXPECT_NO_THROW(parse("{loss: 0.1, loss_at_range: 0.1}"));         // same as loss: harmless
  EXPECT_THROW(parse("{max_payload: 0}"), demir::InputError);
  try {
    parse("{duplicate: 2}");
    FAIL() << "accepted a probability of 2";
  } catch (const demir::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("duplicate"), std::string::npos) << e.what();
  }
  const auto p = parse("{range: 30, loss: 0.1, loss_at_range: 0.5}");
  EXPECT_DOUBLE_EQ(p.loss_at(0), 0.1);
  EXPECT_DOUBLE_EQ(p.loss_at(15), 0.3);
  EXPECT_DOUBLE_EQ(p.loss_at(30), 0.5);
}

TEST(RadioModel, LossRisesWithDistance) {
  RadioModel m(parse("{range: 100, loss: 0.0, loss_at_range: 0.8}"), 3);
  Env env;
  env.pos = {{"a", {0, 0}}, {"near", {10, 0}}, {"far", {90, 0}}};
  int near = 0, far = 0;
  for (std::uint64_t i = 0; i < 5000; ++i) {
    const auto o = m.transmit("a", i, 0.0, 10, {"near", "far"}, env);
    for (const auto& c : o.deliveries) (c.receiver == "near" ? near : far)++;
  }
  EXPECT_NEAR(near / 5000.0, 1.0 - 0.08, 0.02);
  EXPECT_NEAR(far / 5000.0, 1.0 - 0.72, 0.02);
}

TEST(RadioModel, RobotsWithoutPositionAreOffTheAir) {
  RadioModel m(parse("{}"), 1);
  Env env;
  env.off = {"dead"};
  const auto o = m.transmit("a", 0, 0.0, 1, {"b", "dead"}, env);
  ASSERT_EQ(o.deliveries.size(), 1u);
  EXPECT_EQ(o.deliveries[0].receiver, "b");
  EXPECT_EQ(o.dropped, 1u);
  const auto silent = m.transmit("dead", 0, 0.0, 1, {"a", "b"}, env);
  EXPECT_TRUE(silent.deliveries.empty());
  EXPECT_EQ(silent.dropped, 2u);
}

TEST(RadioModel, BandwidthQueuesMessagesOnAir) {
  // 1000 bytes/s: a 100-byte message takes 0.1 s on air; three sent at once leave at 0.1, 0.2, 0.3.
  RadioModel m(parse("{bandwidth: 1000, latency: 0.05, queue: 300}"), 1);
  Env env;
  std::vector<double> at;
  for (std::uint64_t i = 0; i < 3; ++i) {
    const auto o = m.transmit("a", i, 0.0, 100, {"b"}, env);
    ASSERT_EQ(o.deliveries.size(), 1u);
    at.push_back(o.deliveries[0].at);
  }
  EXPECT_DOUBLE_EQ(at[0], 0.15);
  EXPECT_DOUBLE_EQ(at[1], 0.25);
  EXPECT_DOUBLE_EQ(at[2], 0.35);
  // 300 bytes are waiting, the whole queue: the fourth is dropped.
  const auto full = m.transmit("a", 3, 0.0, 100, {"b", "c"}, env);
  EXPECT_TRUE(full.deliveries.empty());
  EXPECT_EQ(full.dropped, 2u);
  // Another sender has its own air.
  EXPECT_DOUBLE_EQ(m.transmit("z", 0, 0.0, 100, {"b"}, env).deliveries.at(0).at, 0.15);
  // Once the queue has drained, sending works again and starts when sent.
  EXPECT_DOUBLE_EQ(m.transmit("a", 4, 1.0, 100, {"b"}, env).deliveries.at(0).at, 1.15);
}

TEST(RadioModel, JitterNeverReordersOneSender) {
  RadioModel m(parse("{latency: 0.1, jitter: 0.5}"), 9);
  Env env;
  double last = 0;
  bool varied = false;
  for (std::uint64_t i = 0; i < 1000; ++i) {
    const double at = m.transmit("a", i, i * 0.01, 1, {"b"}, env).deliveries.at(0).at;
    EXPECT_GE(at, last);
    EXPECT_GE(at, i * 0.01 + 0.1);
    varied = varied || at > i * 0.01 + 0.1 + 1e-9;
    last = at;
  }
  EXPECT_TRUE(varied) << "jitter had no effect";
}

TEST(RadioModel, DrawsDependOnlyOnTheirKey) {
  // The order in which senders reach the model must not change any outcome.
  const auto p = parse("{loss: 0.5, jitter: 0.2, duplicate: 0.3}");
  Env env;
  RadioModel one(p, 42), two(p, 42);
  std::map<std::string, std::string> seen1, seen2;
  auto key = [](const demir::comms::Outcome& o) {
    std::string s;
    for (const auto& c : o.deliveries) s += c.receiver + "@" + std::to_string(c.at) + "x" + std::to_string(c.copies) + ";";
    return s;
  };
  for (std::uint64_t i = 0; i < 200; ++i) seen1["a" + std::to_string(i)] = key(one.transmit("a", i, 0.0, 1, {"b", "c"}, env));
  for (std::uint64_t i = 0; i < 200; ++i) seen1["b" + std::to_string(i)] = key(one.transmit("b", i, 0.0, 1, {"a", "c"}, env));
  for (std::uint64_t i = 0; i < 200; ++i) {  // interleaved the other way
    seen2["b" + std::to_string(i)] = key(two.transmit("b", i, 0.0, 1, {"a", "c"}, env));
    seen2["a" + std::to_string(i)] = key(two.transmit("a", i, 0.0, 1, {"b", "c"}, env));
  }
  EXPECT_EQ(seen1, seen2);
  EXPECT_NE(RadioModel::draw(1, "a", 0, "b", 1), RadioModel::draw(2, "a", 0, "b", 1));
}

TEST(RadioModel, DuplicationRate) {
  RadioModel m(parse("{duplicate: 0.25}"), 5);
  Env env;
  int twice = 0;
  for (std::uint64_t i = 0; i < 4000; ++i) twice += m.transmit("a", i, 0, 1, {"b"}, env).deliveries.at(0).copies == 2;
  EXPECT_NEAR(twice / 4000.0, 0.25, 0.02);
}

TEST(Mailbox, ReleasesByTimeThenSenderThenSequence) {
  demir::comms::Mailbox box;
  box.post("c", 2.0, 0, {"b", "c", "late"});
  box.post("c", 1.0, 1, {"b", "", "b1"});
  box.post("c", 1.0, 0, {"b", "", "b0"});
  box.post("c", 1.0, 5, {"a", "c", "a5"});
  EXPECT_EQ(box.next(), std::optional<double>(1.0));
  const auto got = box.take("c", 1.5);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].payload, "a5");
  EXPECT_EQ(got[1].payload, "b0");
  EXPECT_EQ(got[2].payload, "b1");
  EXPECT_EQ(got[1].to, "") << "a broadcast keeps its empty receiver";
  EXPECT_EQ(box.pending(), 1u);
  EXPECT_EQ(box.clear(), 1u);
  EXPECT_FALSE(box.next());
}

TEST(Mailbox, KeepsOrderAcrossPartialTakes) {
  demir::comms::Mailbox box;
  std::mt19937_64 rng(4);
  std::vector<std::pair<double, std::string>> posted;
  for (std::uint64_t i = 0; i < 300; ++i) {
    const double at = static_cast<double>(rng() % 20);
    const std::string from = rng() % 2 ? "x" : "y";
    box.post("r", at, i, {from, "r", std::to_string(at) + from + std::to_string(1000 + i)});
    posted.emplace_back(at, from + std::to_string(1000 + i));
  }
  std::vector<std::string> got;
  for (double now = 0; now < 20; now += 3.5)
    for (auto& m : box.take("r", now)) got.push_back(m.payload);
  for (auto& m : box.take("r", 100)) got.push_back(m.payload);
  std::sort(posted.begin(), posted.end());
  ASSERT_EQ(got.size(), posted.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], std::to_string(posted[i].first) + posted[i].second);
}

TEST(Frame, RoundTrips) {
  demir::comms::Frame f{demir::comms::FrameKind::delivery, 123456789012345ULL, 17.25, "robot-1", "", std::string("\0x\xff", 3)};
  const std::string bytes = demir::comms::encode(f);
  EXPECT_EQ(bytes.size(), demir::comms::kFrameHeaderSize + 7 + 3);
  std::string why;
  const auto back = demir::comms::decode(bytes, 1024, why);
  ASSERT_TRUE(back) << why;
  EXPECT_EQ(back->kind, f.kind);
  EXPECT_EQ(back->seq, f.seq);
  EXPECT_EQ(back->time, f.time);
  EXPECT_EQ(back->from, f.from);
  EXPECT_EQ(back->to, f.to);
  EXPECT_EQ(back->payload, f.payload);
  EXPECT_THROW(demir::comms::encode({demir::comms::FrameKind::data, 0, 0, std::string(300, 'r'), "", ""}), demir::InputError);
}

TEST(Frame, RefusesEachKindOfDamageWithAReason) {
  const std::string good = demir::comms::encode({demir::comms::FrameKind::data, 1, 0.5, "a", "b", "payload"});
  std::string why;
  auto refused = [&](std::string bytes, std::size_t max_payload, const char* expect) {
    why.clear();
    EXPECT_FALSE(demir::comms::decode(bytes, max_payload, why));
    EXPECT_NE(why.find(expect), std::string::npos) << why;
  };
  refused(good.substr(0, 10), 100, "truncated");
  refused(good.substr(0, good.size() - 1), 100, "truncated");
  refused(good + "x", 100, "trailing");
  refused(good, 3, "oversized");
  std::string v = good;
  v[2] = 7;
  refused(v, 100, "version 7");
  std::string k = good;
  k[3] = 9;
  refused(k, 100, "kind");
  std::string m = good;
  m[0] = 'X';
  refused(m, 100, "magic");
  std::string t = good;
  for (int i = 16; i < 24; ++i) t[i] = '\xff';  // NaN
  refused(t, 100, "time");
}

TEST(Frame, RandomBytesNeverCrash) {
  std::mt19937_64 rng(1);
  const std::string good = demir::comms::encode({demir::comms::FrameKind::data, 1, 0.5, "a", "b", "payload"});
  std::string why;
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string b = good;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int f = 0; f < flips; ++f) b[rng() % b.size()] = static_cast<char>(rng());
    if (rng() % 4 == 0) b.resize(rng() % (b.size() + 8), 'z');
    if (demir::comms::decode(b, 1 << 20, why)) ++accepted;  // e.g. a flipped payload byte is still a frame
  }
  EXPECT_LT(accepted, 20000);
}

}  // namespace
