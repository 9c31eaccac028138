// --quiet on `demir world` and `demir launch`, with the real executables: the world's join lines
// go with the progress lines, while what a peer did wrong is still said on stderr.
#include "dist_fixture.hpp"
#include "raw_peer.hpp"

#include <gtest/gtest.h>

namespace {

using namespace demir::test;

TEST(Quiet, AQuietWorldSaysNothingOfJoinsButStillNamesRefusals) {
  World w("quiet_world", kWarmup, {"--quiet"});
  ASSERT_FALSE(w.endpoint.empty());
  RawPeer forger(w.endpoint, "forger");
  EXPECT_FALSE(forger.hello("r1", std::string(32, 'x')).accepted());
  const std::vector<std::string> robots{"r1", "r2", "r3", "r4"};
  std::vector<std::unique_ptr<Child>> agents;
  for (const auto& r : robots) agents.push_back(w.agent(r));
  const auto code = w.child->wait(90);
  ASSERT_TRUE(code) << "the world did not finish";
  EXPECT_EQ(*code, 0) << slurp(w.out / "world.log");
  for (std::size_t i = 0; i < robots.size(); ++i) {
    EXPECT_EQ(agents[i]->wait(20), 0) << robots[i];
    EXPECT_NE(slurp(w.out / ("agent-" + robots[i] + ".log")).find("joined the world"), std::string::npos) << robots[i];
  }
  const auto log = slurp(w.out / "world.log");
  EXPECT_EQ(log.find("joined"), std::string::npos) << log;
  EXPECT_NE(log.find("refused an agent (connection forger): config mismatch"), std::string::npos) << log;
}

// launch hands --quiet to its world, whose stderr is launch's own.
TEST(Quiet, LaunchSaysWhoJoinedOnlyWithoutQuiet) {
  for (const bool quiet : {false, true}) {
    const auto out = fresh(quiet ? "quiet_launch" : "loud_launch");
    const auto log = out / "stderr.log";
    ASSERT_EQ(demir_cli("launch " + kWarmup + " --deterministic-summary --out " + (out / "run").string() +
                        (quiet ? " --quiet" : "") + " 2>" + log.string()),
              0)
        << slurp(log);
    const auto text = slurp(log);
    if (quiet) EXPECT_EQ(text.find("joined"), std::string::npos) << text;
    else EXPECT_NE(text.find("demir world: robot r4 joined"), std::string::npos) << text;
  }
}

}  // namespace
