// `ideal` has two delivery paths: the instant log (no loss, latency or duplication) and the
// mailbox behind the radio model. Both must hand every robot the same messages in the same
// order, with the same counts: the log is an optimisation, not a different radio. The loss
// 1e-300 forces the mailbox path without losing anything.
#include <demir/config/params.hpp>
#include <demir/interfaces/transport.hpp>
#include <demir/plugin/loader.hpp>

#include <gtest/gtest.h>

#include <map>

namespace {

class Env final : public demir::TransportEnvironment {
 public:
  [[nodiscard]] std::optional<demir::Vec2> position(const std::string& robot) const override {
    if (off.count(robot)) return std::nullopt;
    return demir::Vec2{0, 0};
  }
  [[nodiscard]] double now() const override { return t; }
  [[nodiscard]] std::uint64_t placement() const override { return placement_known ? epoch : 0; }
  void take_off(const std::string& robot) { off[robot] = true, ++epoch; }
  std::map<std::string, bool> off;
  double t{0.0};
  std::uint64_t epoch{1};
  bool placement_known{true};
};

// Ids whose team order is not their sorted order, so release order by id rank is visible.
const std::vector<std::string> kTeam{"r2", "r10", "r1", "r3"};

struct Trace {
  std::vector<std::string> lines;
  demir::TransportStats stats, before_close;
};

Trace run(const std::string& params, bool placement_known) {
  demir::PluginLoader loader;
  auto t = loader.create<demir::Transport>("ideal", demir::Params(YAML::Load(params), "<test>"));
  Env env;
  env.placement_known = placement_known;
  t->open(kTeam, kTeam, env, 5);
  Trace trace;
  auto take_all = [&] {
    for (const auto& r : kTeam)
      for (const auto& e : t->receive_shared(r)) trace.lines.push_back(r + " <- " + e->from + " " + e->payload.str());
  };
  // A round in team order, as the runner sends: every robot broadcasts, some also unicast.
  for (int round = 0; round < 3; ++round) {
    for (const auto& r : kTeam) {
      t->send({r, "", "hello " + std::to_string(round)});
      if (r != "r1") t->send({r, "r1", "bid " + std::to_string(round)});
    }
    t->send({"r3", "r3", "self"});
    t->send({"r3", "nobody", "lost"});
    // One receiver reads in the middle of a round: the rest of the round comes in its next take.
    for (const auto& e : t->receive_shared("r10")) trace.lines.push_back("r10 <- " + e->from + " " + e->payload.str());
    t->send({"r1", "", "late " + std::to_string(round)});
    if (round == 1) {
      env.take_off("r2");  // what was sent before still reaches it; nothing after does
      t->send({"r10", "", "after r2 left"});
      t->send({"r2", "", "from the grave"});
      t->send({"r1", "r2", "to the grave"});
    }
    take_all();
    env.t += 1.0;
  }
  t->send({"r3", "", "never read"});
  trace.before_close = t->stats();
  t->close();
  trace.stats = t->stats();
  return trace;
}

TEST(IdealPaths, InstantLogDeliversWhatTheMailboxDoes) {
  const auto mailbox = run("{loss: 1.0e-300}", true);
  for (const bool known : {true, false}) {
    const auto log = run("{}", known);
    EXPECT_EQ(log.lines, mailbox.lines) << (known ? "placement known" : "placement unknown");
    EXPECT_EQ(log.stats.sent, mailbox.stats.sent);
    EXPECT_EQ(log.stats.delivered, mailbox.stats.delivered);
    EXPECT_EQ(log.stats.dropped, mailbox.stats.dropped);
  }
  // The order is by id rank within an instant: r1's broadcast comes before r10's, r2's, r3's.
  std::vector<std::string> first_of_r3;
  for (const auto& l : mailbox.lines)
    if (l.rfind("r3 <- ", 0) == 0 && first_of_r3.size() < 3) first_of_r3.push_back(l);
  EXPECT_EQ(first_of_r3, (std::vector<std::string>{"r3 <- r1 hello 0", "r3 <- r1 late 0", "r3 <- r10 hello 0"}));
  // Off the air: r2 hears nothing sent after it left, and its own sends are dropped.
  for (const auto& l : mailbox.lines) {
    EXPECT_EQ(l.find("from the grave"), std::string::npos) << l;
    EXPECT_NE(l, "r2 <- r10 after r2 left");
  }
  EXPECT_GT(mailbox.stats.dropped, 0u);
}

// Forty senders in one instant: a take of more than a few entries sorts them by rank in another
// way (a counting sort) than a take of a few (an insertion sort).
std::vector<std::string> round_of(const std::string& params, int robots) {
  std::vector<std::string> team;
  for (int i = robots; i >= 1; --i) team.push_back("r" + std::to_string(i));  // r40 .. r1: rank order differs
  demir::PluginLoader loader;
  auto t = loader.create<demir::Transport>("ideal", demir::Params(YAML::Load(params), "<test>"));
  Env env;
  t->open(team, team, env, 5);
  std::vector<std::string> lines;
  for (int k = 0; k < 2; ++k)
    for (const auto& r : team) t->send({r, "", r + "/" + std::to_string(k)});
  for (const auto& r : {"r1", "r17", "r40"})
    for (const auto& e : t->receive_shared(r)) lines.push_back(std::string(r) + " <- " + e->payload.str());
  t->close();
  return lines;
}

TEST(IdealPaths, ManySendersInOneInstantKeepTheMailboxOrder) {
  const auto log = round_of("{}", 40), mailbox = round_of("{loss: 1.0e-300}", 40);
  ASSERT_EQ(log.size(), 3u * 39 * 2);
  EXPECT_EQ(log, mailbox);
  EXPECT_EQ(log.front(), "r1 <- r10/0");  // "r10" < "r11" < ... < "r2": by id, then by the sender's order
  EXPECT_EQ(log[1], "r1 <- r10/1");
}

TEST(IdealPaths, UnreadMessagesAreDroppedAtClose) {
  // "never read" reaches the three robots still on the air but r3; r2 left: two copies.
  for (const char* params : {"{}", "{loss: 1.0e-300}"}) {
    const auto t = run(params, true);
    EXPECT_EQ(t.stats.dropped - t.before_close.dropped, 2u) << params;
    EXPECT_EQ(t.stats.delivered, t.before_close.delivered) << params;
  }
}

}  // namespace
